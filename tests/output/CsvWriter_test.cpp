#include "output/CsvWriter.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/Error.h"
#include "output/Channels.h"

namespace railcar {
namespace {

namespace fs = std::filesystem;

class CsvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static int counter = 0;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("railcar_csv_" + std::string(info->name()) + "_" + std::to_string(::getpid()) + "_" +
            std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> filesInDir() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    return names;
  }
  void writeRaw(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  static std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  // Message of the railcar::Error thrown by f ("" if none).
  template <class F>
  static std::string errorOf(F&& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(CsvTest, RoundTripIsExact) {
  TimeSeries ts({"carbody_roll_deg", "centerplate_front_lb", "freight_lateral_accel_g"});
  const std::vector<double> awkward = {0.1, 1.0 / 3.0, -123456.789012345, 1e-300, -0.0,
                                       6.02214076e23, 3.141592653589793, 2.5e-7};
  for (std::size_t i = 0; i < 200; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    ts.append(t, {awkward[i % awkward.size()] * (1.0 + 1e-3 * i), std::sin(t) * 105000.0,
                  std::nextafter(1.5 * std::cos(7.0 * t), 10.0)});
  }
  const std::string p = path("run.csv");
  writeTimeSeriesCsv(ts, p);

  const std::string text = slurp(p);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "time_s,carbody_roll_deg,centerplate_front_lb,freight_lateral_accel_g");

  const TimeSeries back = readTimeSeriesCsv(p);
  ASSERT_EQ(back.channelNames(), ts.channelNames());
  ASSERT_EQ(back.size(), ts.size());
  EXPECT_EQ(back.time(), ts.time());
  for (std::size_t c = 0; c < ts.channelNames().size(); ++c) {
    EXPECT_EQ(back.column(c), ts.column(c)) << ts.channelNames()[c];
  }
  EXPECT_EQ(filesInDir(), std::vector<std::string>{"run.csv"});  // no temporary left over
}

TEST_F(CsvTest, RoundTripOfAllStandardChannels) {
  const auto names = channels::standardNames();
  TimeSeries ts(names);
  std::vector<double> v(names.size());
  for (int i = 0; i < 50; ++i) {
    for (std::size_t c = 0; c < v.size(); ++c) v[c] = std::sin(0.1 * i + 0.37 * c) * (c + 1);
    ts.append(1e-3 * i, v);
  }
  writeTimeSeriesCsv(ts, path("all.csv"));
  const TimeSeries back = readTimeSeriesCsv(path("all.csv"));
  ASSERT_EQ(back.channelNames(), names);
  for (std::size_t c = 0; c < names.size(); ++c) EXPECT_EQ(back.column(c), ts.column(c));
}

TEST_F(CsvTest, EmptySeriesWritesHeaderOnly) {
  TimeSeries ts({"carbody_roll_deg"});
  writeTimeSeriesCsv(ts, path("empty.csv"));
  EXPECT_EQ(slurp(path("empty.csv")), "time_s,carbody_roll_deg\n");
  EXPECT_EQ(readTimeSeriesCsv(path("empty.csv")).size(), 0u);
}

TEST_F(CsvTest, NaNThrowsWithExactMessageAndLeavesNoFile) {
  TimeSeries ts({"carbody_lateral_in", "carbody_roll_deg"});
  ts.append(0.0, {0.0, 0.0});
  ts.append(0.617, {0.1, 1.0});
  ts.append(1.234, {0.2, std::numeric_limits<double>::quiet_NaN()});
  ts.append(1.851, {std::numeric_limits<double>::quiet_NaN(), 2.0});
  const std::string p = path("run.csv");
  EXPECT_EQ(errorOf([&] { writeTimeSeriesCsv(ts, p); }),
            "channel carbody_roll_deg is not finite at t = 1.234 s");
  EXPECT_FALSE(fs::exists(p));
  EXPECT_TRUE(filesInDir().empty());
}

TEST_F(CsvTest, InfinityThrowsAndKeepsThePreviousFile) {
  const std::string p = path("run.csv");
  writeRaw("run.csv", "previous contents\n");
  TimeSeries ts({"centerplate_front_lb"});
  ts.append(0.0, {1.0});
  ts.append(0.5, {-std::numeric_limits<double>::infinity()});
  EXPECT_EQ(errorOf([&] { writeTimeSeriesCsv(ts, p); }),
            "channel centerplate_front_lb is not finite at t = 0.5 s");
  EXPECT_EQ(slurp(p), "previous contents\n");
  EXPECT_EQ(filesInDir(), std::vector<std::string>{"run.csv"});
}

TEST_F(CsvTest, NonFiniteTimeThrows) {
  TimeSeries ts({"x_in"});
  ts.append(0.0, {1.0});
  ts.append(std::numeric_limits<double>::quiet_NaN(), {1.0});
  EXPECT_EQ(errorOf([&] { writeTimeSeriesCsv(ts, path("t.csv")); }),
            "time_s is not finite at sample 1");
  EXPECT_TRUE(filesInDir().empty());
}

TEST_F(CsvTest, OverwritesAnExistingFile) {
  writeRaw("run.csv", "old\n");
  TimeSeries ts({"x_in"});
  ts.append(0.0, {2.0});
  writeTimeSeriesCsv(ts, path("run.csv"));
  EXPECT_EQ(slurp(path("run.csv")), "time_s,x_in\n0,2\n");
}

TEST_F(CsvTest, UnwritableDirectoryThrows) {
  TimeSeries ts({"x_in"});
  ts.append(0.0, {2.0});
  const std::string p = path("no_such_dir/run.csv");
  const std::string msg = errorOf([&] { writeTimeSeriesCsv(ts, p); });
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot write"), std::string::npos) << msg;
}

TEST_F(CsvTest, ReadAcceptsCrLfAndBlankLines) {
  writeRaw("crlf.csv", "time_s,a_in,b_lb\r\n0,1,2\r\n0.5, 3 ,+4e3\r\n\r\n");
  const TimeSeries ts = readTimeSeriesCsv(path("crlf.csv"));
  ASSERT_EQ(ts.size(), 2u);
  EXPECT_EQ(ts.channelNames(), (std::vector<std::string>{"a_in", "b_lb"}));
  EXPECT_EQ(ts.time()[1], 0.5);
  EXPECT_EQ(ts.column("a_in")[1], 3.0);
  EXPECT_EQ(ts.column("b_lb")[1], 4000.0);
}

TEST_F(CsvTest, ReadErrorsAreClear) {
  const std::string missing = path("missing.csv");
  std::string msg = errorOf([&] { readTimeSeriesCsv(missing); });
  EXPECT_EQ(msg.rfind(missing + ": file: cannot open", 0), 0u) << msg;

  writeRaw("empty.csv", "");
  msg = errorOf([&] { readTimeSeriesCsv(path("empty.csv")); });
  EXPECT_EQ(msg, path("empty.csv") + ": header: the file is empty (expected a header line starting with time_s)");

  writeRaw("header.csv", "t,a_in\n0,1\n");
  msg = errorOf([&] { readTimeSeriesCsv(path("header.csv")); });
  EXPECT_EQ(msg, path("header.csv") + ": header: the first column must be time_s, found 't'");

  writeRaw("dup.csv", "time_s,a_in,a_in\n0,1,2\n");
  msg = errorOf([&] { readTimeSeriesCsv(path("dup.csv")); });
  EXPECT_NE(msg.find("duplicate channel name 'a_in'"), std::string::npos) << msg;

  writeRaw("count.csv", "time_s,a_in,b_in\n0,1,2\n0.1,1\n");
  msg = errorOf([&] { readTimeSeriesCsv(path("count.csv")); });
  EXPECT_EQ(msg, path("count.csv") + ": line 3: expected 3 values (time_s and 2 channels), found 2");

  writeRaw("nan.csv", "time_s,a_in\n0,1\n0.1,abc\n");
  msg = errorOf([&] { readTimeSeriesCsv(path("nan.csv")); });
  EXPECT_EQ(msg, path("nan.csv") + ": line 3, column a_in: 'abc' is not a number");

  writeRaw("inf.csv", "time_s,a_in\n0,inf\n");
  msg = errorOf([&] { readTimeSeriesCsv(path("inf.csv")); });
  EXPECT_EQ(msg, path("inf.csv") + ": line 2, column a_in: 'inf' is not a finite number");

  writeRaw("time.csv", "time_s,a_in\n0,1\n0.2,1\n0.2,1\n");
  msg = errorOf([&] { readTimeSeriesCsv(path("time.csv")); });
  EXPECT_EQ(msg, path("time.csv") + ": line 4, column time_s: time 0.2 s does not increase (previous 0.2 s)");

  writeRaw("emptyname.csv", "time_s,,b_in\n0,1,2\n");
  msg = errorOf([&] { readTimeSeriesCsv(path("emptyname.csv")); });
  EXPECT_EQ(msg, path("emptyname.csv") + ": header: column 2 has an empty name");

  // Bad files are InputErrors (file and field accessible).
  try {
    readTimeSeriesCsv(path("nan.csv"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path("nan.csv"));
    EXPECT_EQ(e.field(), "line 3, column a_in");
  }
}

TEST_F(CsvTest, TextFileIsWrittenAtomically) {
  const std::string p = path("summary.json");
  writeTextFileAtomically(p, "{\"a\": 1}\n");
  EXPECT_EQ(slurp(p), "{\"a\": 1}\n");
  writeTextFileAtomically(p, "{}\n");
  EXPECT_EQ(slurp(p), "{}\n");
  EXPECT_EQ(filesInDir(), std::vector<std::string>{"summary.json"});

  const std::string bad = path("nope/summary.json");
  const std::string msg = errorOf([&] { writeTextFileAtomically(bad, "{}"); });
  EXPECT_EQ(msg.rfind("cannot write '" + bad + "': ", 0), 0u) << msg;
}

TEST_F(CsvTest, RelativePathInCurrentDirectory) {
  const fs::path old = fs::current_path();
  fs::current_path(dir_);
  std::string msg = errorOf([] { writeTextFileAtomically("plain.txt", "x"); });
  fs::current_path(old);
  EXPECT_EQ(msg, "");
  EXPECT_EQ(slurp(path("plain.txt")), "x");
}

}  // namespace
}  // namespace railcar
