#pragma once
#include <stdexcept>
#include <string>

namespace railcar {

/// Every user-facing failure (bad input file, impossible option, diverging run)
/// is a railcar::Error. The message names the file, the field and what was
/// expected; the program prints it to stderr and exits non-zero.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Input-data error in a file: "FILE: FIELD: MESSAGE".
class InputError : public Error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& message)
      : Error(file + ": " + field + ": " + message), file_(file), field_(field) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  std::string field_;
};

/// Check that stays on in Release builds (never assert on data): throws
/// railcar::Error naming the component, the parameter and its value.
#define RAILCAR_CHECK(cond, component, message)                                       \
  do {                                                                                \
    if (!(cond)) throw ::railcar::Error(std::string(component) + ": " + (message)); \
  } while (0)

}  // namespace railcar
