#include "core/InputSpelling.h"

#include <atomic>

namespace railcar {

namespace {
std::atomic<InputSpelling> g_spelling{nullptr};
}  // namespace

void setInputSpelling(InputSpelling spelling) { g_spelling.store(spelling); }

std::string spellInput(const std::string& argument, const std::string& value) {
  if (const InputSpelling s = g_spelling.load()) return s(argument, value);
  return value.empty() ? argument : argument + " = " + value;
}

std::string argumentMessage(const ArgumentError& e) {
  // the prefix names the input alone or with the value the message is about ("--bounds KEY")
  const InputSpelling s = g_spelling.load();
  const std::string name = s ? s(e.argument(), "") : e.argument();
  return (e.value().empty() ? name : name + " " + e.value()) + ": " + e.message();
}

std::string userMessage(const std::exception& e) {
  if (const auto* a = dynamic_cast<const ArgumentError*>(&e)) return argumentMessage(*a);
  return e.what();
}

}  // namespace railcar
