#include "core/YamlReader.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/NumberText.h"

#if defined(__SANITIZE_ADDRESS__)
#define RAILCAR_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RAILCAR_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef RAILCAR_ADDRESS_SANITIZER
#define RAILCAR_ADDRESS_SANITIZER 0
#endif

namespace railcar::yaml {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A plain scalar: written without quotes and without an explicit tag
/// (yaml-cpp tags plain scalars "?" and quoted or block scalars "!").
bool isPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

/// yaml-cpp 0.7 loops forever on a ',' that starts a token outside a flow collection (`,` or
/// `"x",` or `!t ,` at document level; found by fuzz_scenario, tests/corpus/scenario/
/// hang-leading-comma.yaml), or that follows a quote character on its line (`"x""x""",`,
/// `"x""x"!,`, `"x""x"<tab>,`; found by fuzz_vehicle, tests/corpus/vehicle/hang-quote-run-comma*:
/// valid YAML never has a ',' after a quoted scalar outside a flow collection; a plain scalar
/// such as `it's,x` is refused with them, the price of a check that cannot miss the hang). Returns the (line, column) of the first such ',', from 1; {0, 0} if
/// none. A ',' inside a plain scalar (`a: x,y`), a quoted scalar, a comment or a flow collection
/// is fine.
std::pair<std::size_t, std::size_t> strayComma(const std::string& text) {
  std::size_t line = 1, line_start = 0, depth = 0;
  char quote = 0;              // '"' or '\'' while inside a quoted scalar
  bool closed_quote = false;   // the last token on this line was a closed quoted scalar
  std::size_t word_start = std::string::npos;   // start of the current plain word on this line
  std::string last_word;       // the previous whitespace-delimited word on this line
  bool quote_in_word = false;  // a quote character earlier on this line (outside quoted scalars)
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = i + 1;
      closed_quote = false;
      word_start = std::string::npos;
      last_word.clear();
      quote_in_word = false;
      continue;
    }
    if (quote != 0) {
      if (quote == '"' && c == '\\') {
        ++i;
      } else if (c == quote) {
        if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
          ++i;
        } else {
          quote = 0;
          closed_quote = true;
          quote_in_word = true;
        }
      }
      continue;
    }
    const bool at_word_start = i == line_start || text[i - 1] == ' ' || text[i - 1] == '\t';
    if (c == '#' && at_word_start) {   // a comment: skip to the end of the line
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == ' ' || c == '\t') {
      if (word_start != std::string::npos) last_word = text.substr(word_start, i - word_start);
      word_start = std::string::npos;
      continue;
    }
    if (c == '"' || c == '\'') quote_in_word = true;
    if ((c == '"' || c == '\'') && at_word_start) {
      quote = c;
      continue;
    }
    if (c == '[' || c == '{') ++depth;
    if ((c == ']' || c == '}') && depth > 0) --depth;
    if (c == ',' && depth == 0) {
      const bool starts_token = word_start == std::string::npos;
      const bool after_node_property =
          !last_word.empty() && (last_word[0] == '!' || last_word[0] == '&' || last_word[0] == '*' ||
                                 last_word == "---" || last_word == "...");
      const bool in_tag = !starts_token && (text[word_start] == '!' || text[word_start] == '&');   // `!,`
      if (in_tag || quote_in_word || (starts_token && (closed_quote || last_word.empty() || after_node_property)))
        return {line, i - line_start + 1};
    }
    if (word_start == std::string::npos) word_start = i;
    closed_quote = false;
  }
  return {0, 0};
}

/// Whether yaml-cpp finishes parsing `text`: yaml-cpp 0.7 loops for ever, allocating, on some
/// malformed inputs with a ',' (strayComma() catches the common forms with a line and column;
/// the fuzzer keeps finding others: `"x""["!,`, NUL bytes before a ','). The parse is tried
/// first in a child process (fork) with a 1 GiB address-space limit and 1 s of CPU time; the
/// loader then parses for real only text that is known to finish. Only text that may hold a ','
/// outside comments is tried so (mayHoldCommaOutsideComments); the rest parses directly.
bool parserFinishes(const std::string& text) {
  const pid_t pid = fork();
  if (pid < 0) return true;   // no child to try it in: parse directly, as before
  if (pid == 0) {
#if !RAILCAR_ADDRESS_SANITIZER
    // Not under AddressSanitizer: its shadow memory already maps terabytes, so any limit on the
    // address space makes every allocation in the child fail and every ','-file look endless
    // (the fuzz build refused them all, and wrote libFuzzer crash files); the time limit remains.
    const rlimit limit{1ul << 30, 1ul << 30};
    setrlimit(RLIMIT_AS, &limit);
#endif
    // One CPU second (SIGXCPU, then SIGKILL at two): yaml-cpp parses the largest model files in
    // milliseconds, and CPU time, unlike wall time, does not stretch on a loaded machine; no core
    // file from the signal.
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    const rlimit cpu{1, 2};
    setrlimit(RLIMIT_CPU, &cpu);
    try {
      (void)YAML::LoadAll(text);
    } catch (...) {
    }
    _exit(0);
  }
  // The child's CPU limit decides; this wall-clock deadline only backs it up (a child that waits
  // instead of looping). A deadline, not a count of 1-ms sleeps, which under load took 12 s.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (r < 0 && errno != EINTR) return true;   // no child to wait for (SIGCHLD ignored): as before
    const timespec one_ms{0, 1000000};
    nanosleep(&one_ms, nullptr);
  }
  kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }   // reaped even when a signal (libFuzzer's alarm) interrupts the wait: no zombie left
  return false;
}

/// Whether `text` may hold a ',' where yaml-cpp's scanner sees one outside a comment (the loop
/// needs one). Conservative: a '#' starts a comment only at a line's start or after a blank, as
/// in YAML, and only while no quoted scalar may be open; once a line's text before its comment
/// holds an odd number of quotes of either kind, a quoted scalar may span lines (yaml-cpp reads a
/// '#' inside one as text: fuzz_vehicle found that form of the loop), and every later ',' counts.
bool mayHoldCommaOutsideComments(const std::string& text) {
  bool quote_may_be_open = false;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + start, end - start);
    std::size_t comment = line.size();
    for (std::size_t i = 0; i < line.size(); ++i)
      if (line[i] == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
        comment = i;
        break;
      }
    const std::string_view code = line.substr(0, comment);
    if (code.find(',') != std::string_view::npos) return true;
    if (std::count(code.begin(), code.end(), '"') % 2 != 0 || std::count(code.begin(), code.end(), '\'') % 2 != 0)
      quote_may_be_open = true;
    if (quote_may_be_open && line.find(',') != std::string_view::npos) return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

YAML::Node loadYamlFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "file", "does not exist");
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "file", "is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "file", "cannot be read");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (const auto [line, column] = strayComma(text); line > 0)
    throw InputError(path, "line " + std::to_string(line) + ", column " + std::to_string(column),
                     "YAML syntax error: unexpected ',' outside a flow collection ([...] or {...})");
  if (text.find('\0') != std::string::npos)
    throw InputError(path, "file", "holds a NUL byte: not a YAML text file");
  if (mayHoldCommaOutsideComments(text) && !parserFinishes(text))
    throw InputError(path, "file",
                     "YAML syntax error: the YAML parser (yaml-cpp 0.7) does not finish on this file, a known "
                     "loop on a misplaced ',' outside a flow collection ([...] or {...}); check the file's syntax");
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    // YAML::Load would silently ignore every document after the first.
    if (documents.size() > 1)
      throw InputError(path, "file",
                       "expected one YAML document, got " + std::to_string(documents.size()));
    return documents.empty() ? YAML::Node() : documents.front();
  } catch (const YAML::ParserException& e) {
    // yaml-cpp counts lines and columns from 0.
    throw InputError(path,
                     "line " + std::to_string(e.mark.line + 1) + ", column " +
                         std::to_string(e.mark.column + 1),
                     "YAML syntax error: " + e.msg);
  }
}

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// Index just past a run of digits starting at i.
std::size_t skipDigits(const std::string& text, std::size_t i) {
  while (i < text.size() && isDigit(text[i])) ++i;
  return i;
}

/// True if `text` is a YAML 1.2 decimal: [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?
/// A linear scan (a regular expression recursed once per character and overflowed the stack
/// on a 100 kB run of digits, issue 15).
bool isDecimal(const std::string& text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  if (i < text.size() && text[i] == '.') {
    const std::size_t j = skipDigits(text, i + 1);
    if (j == i + 1) return false;
    i = j;
  } else {
    const std::size_t j = skipDigits(text, i);
    if (j == i) return false;
    i = j;
    if (i < text.size() && text[i] == '.') i = skipDigits(text, i + 1);
  }
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
    const std::size_t j = skipDigits(text, i);
    if (j == i) return false;
    i = j;
  }
  return i == text.size();
}

bool isOneOf(const std::string& text, std::initializer_list<const char*> words) {
  for (const char* w : words)
    if (text == w) return true;
  return false;
}

}  // namespace

bool isOverlongNumber(const YAML::Node& node) {
  return isPlainScalar(node) && node.Scalar().size() > kMaxNumberLength &&
         node.Scalar().find_first_not_of("0123456789+-.eE") == std::string::npos;
}

std::optional<double> parseNumber(const YAML::Node& node) {
  if (!isPlainScalar(node)) return std::nullopt;
  // YAML 1.2 core schema, decimal forms only (hexadecimal or octal would be
  // a surprise in a physical data file, so they are not numbers here).
  const std::string& text = node.Scalar();
  if (text.size() > kMaxNumberLength) return std::nullopt;   // see isOverlongNumber
  if (isOneOf(text, {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"}))
    return std::numeric_limits<double>::infinity();
  if (isOneOf(text, {"-.inf", "-.Inf", "-.INF"})) return -std::numeric_limits<double>::infinity();
  if (isOneOf(text, {".nan", ".NaN", ".NAN"})) return kNaN;
  if (!isDecimal(text)) return std::nullopt;
  const char* first = text.data() + (text[0] == '+' ? 1 : 0);  // from_chars takes no '+'
  const char* last = text.data() + text.size();
  double value = 0.0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last) return std::nullopt;  // e.g. 1e400: out of range
  return value;
}

bool satisfies(double value, Bound bound) {
  if (!std::isfinite(value)) return false;
  switch (bound) {
    case Bound::Finite: return true;
    case Bound::NonNegative: return value >= 0.0;
    case Bound::Positive: return value > 0.0;
  }
  return false;
}

std::string expectedNumber(Bound bound, const std::string& unit) {
  std::string text;
  switch (bound) {
    case Bound::Finite: text = "a number"; break;
    case Bound::NonNegative: text = "a number >= 0"; break;
    case Bound::Positive: text = "a positive number"; break;
  }
  return unit.empty() ? text : text + " (" + unit + ")";
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: {
      if (isOverlongNumber(node))
        return "a number written with " + std::to_string(node.Scalar().size()) + " characters (at most " +
               std::to_string(kMaxNumberLength) + ")";
      const std::string text = shortened(node.Scalar());
      if (!isPlainScalar(node)) return "the string \"" + text + "\"";
      if (parseNumber(node)) return text;
      return "\"" + text + "\"";
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  return "an empty value";
}

std::string shortened(const std::string& text) {
  constexpr std::size_t kShown = 60;
  if (text.size() <= kShown) return text;
  return text.substr(0, kShown) + "... (" + std::to_string(text.size()) + " characters)";
}

std::string formatNumber(double value) { return roundTripText(value); }

std::string joinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// ---- YamlMap

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlMap YamlMap::document(const YAML::Node& root, const std::string& file) {
  if (!root.IsMap()) throw InputError(file, "top level", "expected a mapping, got " + describe(root));
  return YamlMap(root, file, "");
}

std::string YamlMap::field(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlMap::recordError(const InputError& error) {
  if (!error_) error_ = error;
}

void YamlMap::reportError(const std::string& key, const std::string& message) {
  recordError(InputError(file_, field(key), message));
}

std::optional<YAML::Node> YamlMap::value(const std::string& key) {
  if (std::find(expected_keys_.begin(), expected_keys_.end(), key) == expected_keys_.end())
    expected_keys_.push_back(key);
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  reportError(key, "missing required key");
  return std::nullopt;
}

bool YamlMap::has(const std::string& key) {
  if (std::find(expected_keys_.begin(), expected_keys_.end(), key) == expected_keys_.end())
    expected_keys_.push_back(key);
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  return false;
}

YamlMap YamlMap::nested(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (!node.IsMap()) throw InputError(file, path, "expected a mapping, got " + describe(node));
  return YamlMap(node, file, path);
}

std::vector<std::pair<std::string, YamlMap>> YamlMap::entries(const std::string& key) {
  std::vector<std::pair<std::string, YamlMap>> out;
  const std::optional<YAML::Node> node = value(key);
  if (!node) return out;
  if (!node->IsMap() || node->size() == 0) {
    reportError(key, "expected a mapping of named entries, got " + describe(*node));
    return out;
  }
  for (auto it = node->begin(); it != node->end(); ++it) {
    const std::string name = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    if (!it->second.IsMap()) {
      reportError(key + "." + name, "expected a mapping, got " + describe(it->second));
      continue;
    }
    out.emplace_back(name, YamlMap(it->second, file_, field(key + "." + name)));
  }
  return out;
}

void YamlMap::requireSchema(const std::string& expected) {
  const std::optional<YAML::Node> node = value("schema");
  if (!node) throw InputError(file_, field("schema"), "missing required key");
  if (!node->IsScalar() || node->Scalar() != expected)
    throw InputError(file_, field("schema"), "expected \"" + expected + "\", got " + describe(*node));
}

double YamlMap::number(const std::string& key, Bound bound, const std::string& unit) {
  const std::optional<YAML::Node> node = value(key);
  if (!node) return kNaN;
  const std::optional<double> number = parseNumber(*node);
  if (number && satisfies(*number, bound)) return *number;
  reportError(key, "expected " + expectedNumber(bound, unit) + ", got " + describe(*node));
  return kNaN;
}

double YamlMap::inRange(const std::string& key, const NumberRange& range) {
  const std::optional<YAML::Node> node = value(key);
  if (!node) return kNaN;
  const std::optional<double> number = parseNumber(*node);
  if (number && range.contains(*number)) return *number;
  reportError(key, "expected " + range.expected() + ", got " + describe(*node));
  return kNaN;
}

std::string YamlMap::string(const std::string& key) {
  const std::optional<YAML::Node> node = value(key);
  if (!node) return {};
  if (node->IsScalar() && !node->Scalar().empty()) return node->Scalar();
  reportError(key, "expected a non-empty string, got " + describe(*node));
  return {};
}

std::optional<std::size_t> YamlMap::choiceIndex(const std::string& key,
                                                const std::vector<std::string>& names) {
  const std::optional<YAML::Node> node = value(key);
  if (!node) return std::nullopt;
  if (node->IsScalar()) {
    const auto found = std::find(names.begin(), names.end(), node->Scalar());
    if (found != names.end()) return static_cast<std::size_t>(found - names.begin());
  }
  reportError(key, "expected one of: " + joinNames(names) + "; got " + describe(*node));
  return std::nullopt;
}

std::optional<YamlMap> YamlMap::sectionMap(const std::string& key) {
  const std::optional<YAML::Node> node = value(key);
  if (!node) return std::nullopt;
  if (!node->IsMap()) {
    reportError(key, "expected a mapping, got " + describe(*node));
    return std::nullopt;
  }
  return YamlMap(*node, file_, field(key));
}

std::optional<InputError> YamlMap::firstError() const {
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : describe(it->first);
    if (std::find(expected_keys_.begin(), expected_keys_.end(), key) == expected_keys_.end())
      return InputError(file_, field(shortened(key)),
                        "unknown key (expected one of: " + joinNames(expected_keys_) + ")");
    if (!seen.insert(key).second) return InputError(file_, field(shortened(key)), "duplicate key");
  }
  return error_;
}

void YamlMap::finish() const {
  if (std::optional<InputError> error = firstError()) throw *error;
}

}  // namespace railcar::yaml
