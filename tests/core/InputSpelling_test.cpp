// The library names its inputs, never a program's flags (GUIDE: "Lower layers never name a CLI
// flag"): ArgumentError and the program's spelling of inputs (core/InputSpelling.h), and a scan
// of src/ outside src/app/ for string literals that spell a command-line option.
#include "core/InputSpelling.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "TestPaths.h"

namespace railcar {
namespace {

TEST(InputSpelling, TheLibrarysOwnNamesWithoutAProgram) {
  EXPECT_EQ(spellInput("engine"), "engine");
  EXPECT_EQ(spellInput("engine", "simbody"), "engine = simbody");
  const ArgumentError plain("engine", "unknown engine 'x'");
  EXPECT_STREQ(plain.what(), "unknown engine 'x'");
  EXPECT_EQ(argumentMessage(plain), "engine: unknown engine 'x'");
  const ArgumentError about("class", "expected 1, 2, 3, 4 or 5", "7");
  EXPECT_STREQ(about.what(), "class 7: expected 1, 2, 3, 4 or 5");
  EXPECT_EQ(about.message(), "expected 1, 2, 3, 4 or 5");
  EXPECT_EQ(userMessage(about), "class 7: expected 1, 2, 3, 4 or 5");
  EXPECT_EQ(userMessage(Error("plain")), "plain");
}

std::string spellAsFlag(const std::string& argument, const std::string& value) {
  return "--" + argument + (value.empty() ? "" : " " + value);
}

TEST(InputSpelling, AProgramsSpellingNamesTheInputs) {
  setInputSpelling(&spellAsFlag);
  EXPECT_EQ(spellInput("engine", "simbody"), "--engine simbody");
  EXPECT_EQ(argumentMessage(ArgumentError("class", "expected 1 to 5", "7")), "--class 7: expected 1 to 5");
  EXPECT_EQ(userMessage(ArgumentError("engine", "unknown engine 'x'")), "--engine: unknown engine 'x'");
  setInputSpelling(nullptr);
  EXPECT_EQ(spellInput("engine", "simbody"), "engine = simbody");
}

/// Every string literal of src/ outside src/app/ (the command line's folder) that spells an
/// option ("--engine", " use --carbody") fails, except the reviewed entries below.
TEST(InputSpelling, LowerLayersSpellNoFlag) {
  // reviewed: the provenance lines of docs/validation.md, which `railcar validate --report`
  // writes (a generated document names the command that regenerates it)
  const std::set<std::pair<std::string, std::string>> allowed = {
      {"validation/Validation.cpp", "railcar validate --report docs/"},
      {"validation/Validation.cpp", "railcar validate --reading"},
      {"validation/Validation.cpp", "railcar validate --record"},
  };
  const std::regex literal(R"re("((?:[^"\\\n]|\\.)*)")re");
  const std::regex flag(R"re((^|[\s(`'])--[a-z])re");
  const std::filesystem::path src = RAILCAR_SOURCE_DIR "/src";
  int files = 0;
  std::set<std::pair<std::string, std::string>> used;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(src)) {
    const std::string rel = std::filesystem::relative(entry.path(), src).generic_string();
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || rel.rfind("app/", 0) == 0 || (ext != ".cpp" && ext != ".h")) continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      const auto first = line.find_first_not_of(" \t");
      if (first == std::string::npos || line.compare(first, 2, "//") == 0) continue;   // comments
      for (std::sregex_iterator it(line.begin(), line.end(), literal), end; it != end; ++it) {
        const std::string text = (*it)[1];
        if (!std::regex_search(text, flag)) continue;
        bool ok = false;
        for (const auto& [file, part] : allowed)
          if (file == rel && text.find(part) != std::string::npos) ok = used.insert({file, part}).second || true;
        EXPECT_TRUE(ok) << rel << ":" << number << " spells a command-line flag: \"" << text
                        << "\" (throw ArgumentError or use spellInput(), core/InputSpelling.h)";
      }
    }
  }
  EXPECT_GE(files, 100);
  EXPECT_EQ(used, allowed) << "an allowed entry no longer occurs: remove it";
}

}  // namespace
}  // namespace railcar
