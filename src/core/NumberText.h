#pragma once
// Numbers as text, one way everywhere: the shortest form that reads back to the
// same double, and a strict parse of a whole field.
#include <charconv>
#include <cmath>
#include <string>

namespace railcar {

/// Shortest text that reads back as exactly `value` ("-3", "0.005", "1e-06").
inline std::string roundTripText(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// True, with `value` set, if all of `text` is one finite decimal number.
inline bool parseFiniteNumber(const std::string& text, double& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  const auto result = std::from_chars(first, last, value);
  return !text.empty() && result.ec == std::errc() && result.ptr == last && std::isfinite(value);
}

}  // namespace railcar
