// The building blocks of the input-file loaders: number forms and descriptions.
#include "core/YamlReader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "TestPaths.h"
#include "core/Error.h"

namespace railcar::yaml {
namespace {

YAML::Node scalar(const std::string& text) { return YAML::Load("v: " + text)["v"]; }

TEST(YamlReader, ParseNumber) {
  EXPECT_EQ(parseNumber(scalar("12")), 12.0);
  EXPECT_EQ(parseNumber(scalar("-0.5")), -0.5);
  EXPECT_EQ(parseNumber(scalar("+1e3")), 1000.0);
  EXPECT_EQ(parseNumber(scalar(".5")), 0.5);
  EXPECT_EQ(parseNumber(scalar("5.")), 5.0);
  EXPECT_EQ(parseNumber(scalar("-.inf")), -INFINITY);
  EXPECT_TRUE(std::isnan(parseNumber(scalar(".nan")).value()));
  for (const char* text : {"\"5\"", "'5'", "!!float 5", "0x10", "1_000", "inf", "nan", "5 lb", "1e400",
                           "true", "~", "[5]", "{a: 5}"})
    EXPECT_EQ(parseNumber(scalar(text)), std::nullopt) << text;
}

TEST(YamlReader, ParseNumberGrammarWithoutRecursion) {
  // issue 15: a 100 kB run of digits overflowed the stack of the regular expression
  const YAML::Node digits = scalar(std::string(100000, '1'));
  EXPECT_EQ(parseNumber(digits), std::nullopt);
  EXPECT_TRUE(isOverlongNumber(digits));
  EXPECT_EQ(describe(digits), "a number written with 100000 characters (at most 64)");
  EXPECT_EQ(parseNumber(scalar("1." + std::string(60, '0'))), 1.0);   // 62 characters: read
  EXPECT_EQ(parseNumber(scalar("1e-5")), 1e-5);
  EXPECT_EQ(parseNumber(scalar("+.INF")), INFINITY);
  for (const char* text : {"+", ".", "e5", "1e", "1e+", "1.2.3", "--1", "1e5.0", ". 5", "+-1", "1ee5",
                           ".e5", "-.", "+.nan", "..5", "5e-"})
    EXPECT_EQ(parseNumber(scalar(text)), std::nullopt) << text;
  // a long text is shortened in messages
  const std::string text = describe(scalar(std::string(200, 'a')));
  EXPECT_EQ(text, "\"" + std::string(60, 'a') + "... (200 characters)\"");
}

TEST(YamlReader, Describe) {
  EXPECT_EQ(describe(scalar("-5")), "-5");
  EXPECT_EQ(describe(scalar("heavy")), "\"heavy\"");
  EXPECT_EQ(describe(scalar("\"5\"")), "the string \"5\"");
  EXPECT_EQ(describe(scalar("[1, 2]")), "a list");
  EXPECT_EQ(describe(scalar("{a: 1}")), "a mapping");
  EXPECT_EQ(describe(scalar("")), "an empty value");
  EXPECT_EQ(describe(scalar("null")), "an empty value");
}

TEST(YamlReader, Expectations) {
  EXPECT_EQ(expectedNumber(Bound::Positive, "lb"), "a positive number (lb)");
  EXPECT_EQ(expectedNumber(Bound::NonNegative, "in"), "a number >= 0 (in)");
  EXPECT_EQ(expectedNumber(Bound::Finite, ""), "a number");
  EXPECT_TRUE(satisfies(0.0, Bound::NonNegative));
  EXPECT_FALSE(satisfies(0.0, Bound::Positive));
  EXPECT_FALSE(satisfies(INFINITY, Bound::Finite));
  EXPECT_EQ(formatNumber(-3.0), "-3");
  EXPECT_EQ(formatNumber(0.005), "0.005");
  EXPECT_EQ(formatNumber(331.2), "331.2");
}

// A ',' after a '#' that is not a comment (it is inside a multi-line quoted scalar) still makes
// yaml-cpp 0.7 loop; found by fuzz_vehicle once the guard ran under ASan. The guard must catch it.
TEST(YamlReader, CommaAfterQuotedHashIsGuarded) {
  const std::string path = std::string(RAILCAR_SOURCE_DIR) + "/tests/corpus/vehicle/hang-quoted-comment.yaml";
  try {
    (void)loadYamlFile(path);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": file: YAML syntax error: the YAML parser (yaml-cpp 0.7) does not finish on this file, a "
                     "known loop on a misplaced ',' outside a flow collection ([...] or {...}); check the file's syntax");
  }
}

}  // namespace
}  // namespace railcar::yaml
