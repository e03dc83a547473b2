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

/// A bad value of one of a library function's inputs (an option of a run, not a file's field).
/// The library names the input by its own name (`argument`: "engine", "speed_mph", "class") and
/// never by how a program spells it: what() is "MESSAGE", or "ARGUMENT VALUE: MESSAGE" when the
/// message is about one `value` of the input (a key of "bounds", the class 7 of "class"). The
/// program in front adds its own spelling (core/InputSpelling.h): the CLI prints
/// "--engine: MESSAGE" and "--class 7: MESSAGE", Python "engine: MESSAGE".
class ArgumentError : public Error {
 public:
  ArgumentError(const std::string& argument, const std::string& message, const std::string& value = "")
      : Error(value.empty() ? message : argument + " " + value + ": " + message),
        argument_(argument), value_(value), message_(message) {}
  const std::string& argument() const { return argument_; }
  const std::string& value() const { return value_; }
  const std::string& message() const { return message_; }

 private:
  std::string argument_;
  std::string value_;
  std::string message_;
};

/// Check that stays on in Release builds (never assert on data): throws
/// railcar::Error naming the component, the parameter and its value.
#define RAILCAR_CHECK(cond, component, message)                                       \
  do {                                                                                \
    if (!(cond)) throw ::railcar::Error(std::string(component) + ": " + (message)); \
  } while (0)

}  // namespace railcar
