// Geometry files: read back to round-off in ft/in and m/mm, the documented channel mapping,
// anti-aliasing and band-pass, bad input named by file, line and column, and a run on the
// measured-file form of the rocking case equal to the built-in rocking case.
#include <cmath>
#include <cstdio>
#include <thread>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "core/Units.h"
#include "engines/EngineRegistry.h"
#include "output/Summary.h"
#include "sim/Simulation.h"
#include "support/ShippedModels.h"
#include "support/TempFiles.h"
#include "track/GeometryFile.h"
#include "track/MeasuredTrack.h"
#include "track/Track.h"
#include "track/TrackSpecLoader.h"

namespace railcar {
namespace {

constexpr double kPi = units::kPi;

/// The known function: four channels (in) of distance s (in).
std::array<double, 4> known(double s) {
  const double ft = s / 12.0;
  return {0.4 * std::sin(2 * kPi * ft / 57.3) + 0.1 * std::cos(2 * kPi * ft / 13.1),
          -0.3 * std::sin(2 * kPi * ft / 41.0 + 0.3), 0.2 * std::cos(2 * kPi * ft / 77.7),
          0.05 * std::sin(2 * kPi * ft / 23.0) - 0.15};
}

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

MeasuredTrack measured(const std::string& file, double start_in = 0.0) {
  MeasuredSpec spec;
  spec.file = file;
  spec.start_given = true;
  spec.start_in = start_in;
  return MeasuredTrack(spec, WheelBase{}, 0.0);
}

TEST(GeometryFile, AFileOfAKnownFunctionReadsBackToRoundOffInFeetAndInches) {
  test::TempDir dir;
  std::string text = "# a known function\ndistance_ft,left_vertical_in,right_vertical_in,left_alignment_in,right_alignment_in\n";
  for (int k = 0; k <= 500; ++k) {
    const auto f = known(12.0 * k);
    text += num(k) + "," + num(f[0]) + "," + num(f[1]) + "," + num(f[2]) + "," + num(f[3]) + "\n";
  }
  test::writeText(dir.file("t.csv"), text);
  const MeasuredTrack t = measured(dir.file("t.csv"));
  EXPECT_EQ(t.samples().spacing_in(), 12.0);
  for (int k = 0; k <= 500; ++k) {
    const RailPoint p = t.geometry(12.0 * k);
    const auto f = known(12.0 * k);
    EXPECT_NEAR(p.z_left, f[0], 1e-14);
    EXPECT_NEAR(p.z_right, f[1], 1e-14);
    EXPECT_NEAR(p.y_left, f[2], 1e-14);
    EXPECT_NEAR(p.y_right, f[3], 1e-14);
  }
}

TEST(GeometryFile, AFileInMetresAndMillimetresWithMeanAndDifferenceColumnsReadsBackToRoundOff) {
  test::TempDir dir;
  std::string text = "distance_m,surface_mm,cross_level_mm,alignment_mm,gauge_mm\n";
  const double h_m = 0.25;
  for (int k = 0; k <= 600; ++k) {
    const double s_in = k * h_m / 0.0254;
    const auto f = known(s_in);
    const double mm = 25.4;
    text += num(k * h_m) + "," + num(0.5 * (f[0] + f[1]) * mm) + "," + num((f[0] - f[1]) * mm) + "," +
            num(0.5 * (f[2] + f[3]) * mm) + "," + num((f[2] - f[3]) * mm) + "\n";
  }
  test::writeText(dir.file("t.csv"), text);
  const MeasuredTrack t = measured(dir.file("t.csv"));
  for (int k = 0; k <= 600; ++k) {
    const double s_in = t.samples().start_in() + k * t.samples().spacing_in();
    const RailPoint p = t.geometry(s_in);
    const auto f = known(k * h_m / 0.0254);
    // z_left = surface + cross_level / 2, z_right = surface - cross_level / 2 (alike for y)
    EXPECT_NEAR(p.z_left, f[0], 1e-12);
    EXPECT_NEAR(p.z_right, f[1], 1e-12);
    EXPECT_NEAR(p.y_left, f[2], 1e-12);
    EXPECT_NEAR(p.y_right, f[3], 1e-12);
  }
}

/// A file of one sinusoid of each wavelength (ft) and amplitude (in) on the left rail.
std::string sines(const std::vector<std::pair<double, double>>& waves, double h_ft, double length_ft) {
  std::string text = "distance_ft,left_vertical_in,right_vertical_in,left_alignment_in,right_alignment_in\n";
  for (int k = 0; k * h_ft <= length_ft + 1e-9; ++k) {
    const double s = k * h_ft;
    double z = 0.0;
    for (auto [l, a] : waves) z += a * std::sin(2 * kPi * s / l);
    text += num(s) + "," + num(z) + ",0,0,0\n";
  }
  return text;
}

/// A measured spec of `text` in `dir`, leading axle at the file's start.
MeasuredSpec specOf(const test::TempDir& dir, const std::string& text) {
  test::writeText(dir.file("t.csv"), text);
  MeasuredSpec spec;
  spec.file = dir.file("t.csv");
  spec.start_given = true;
  return spec;
}

TEST(GeometryFile, ResamplingRemovesWavelengthsShorterThanTwiceTheNewSpacing) {
  test::TempDir dir;
  MeasuredSpec spec = specOf(dir, sines({{1.25, 0.3}, {64.0, 0.5}}, 0.25, 2048.0));
  spec.spacing_in = 12.0;   // Nyquist wavelength 2 ft: the 1.25 ft wave must go, the 64 ft one stay
  const MeasuredTrack t(spec, WheelBase{}, 0.0);
  EXPECT_EQ(t.samples().spacing_in(), 12.0);
  double worst = 0.0;
  for (double s_ft = 200.0; s_ft < 1800.0; s_ft += 1.0)
    worst = std::max(worst, std::fabs(t.geometry(12.0 * s_ft).z_left - 0.5 * std::sin(2 * kPi * s_ft / 64.0)));
  EXPECT_LT(worst, 2e-3);   // of 0.3 in aliased to 0.3 in without the filter
}

TEST(GeometryFile, TheBandPassKeepsThreeToThreeHundredFeet) {
  test::TempDir dir;
  MeasuredSpec spec = specOf(dir, sines({{1024.0, 1.0}, {64.0, 0.5}}, 1.0, 8192.0));
  spec.band_min_wavelength_in = 3 * 12.0;
  spec.band_max_wavelength_in = 300 * 12.0;
  const MeasuredTrack t(spec, WheelBase{}, 0.0);
  double worst = 0.0;
  for (double s_ft = 1500.0; s_ft < 6500.0; s_ft += 1.0)
    worst = std::max(worst, std::fabs(t.geometry(12.0 * s_ft).z_left - 0.5 * std::sin(2 * kPi * s_ft / 64.0)));
  EXPECT_LT(worst, 2e-3);   // the 1024 ft wave (1 in) is gone, the 64 ft one kept
}

std::string errorOf(const std::string& text, double run_length_in = 0.0, double speed = 0.0) {
  test::TempDir dir;
  const std::string file = dir.file("bad.csv");
  test::writeText(file, text);
  MeasuredSpec spec;
  spec.file = file;
  WheelBase w;
  w.speed_in_per_s = speed;
  w.axle_behind_lead_in = {0.0, 60.0, 480.0, 540.0};
  try {
    MeasuredTrack t(spec, w, run_length_in);
  } catch (const InputError& e) {
    std::string m = e.what();
    return m.substr(file.size() + 2);   // without "FILE: "
  }
  return "no error";
}

const char* kHeader = "distance_ft,left_vertical_in,right_vertical_in,left_alignment_in,right_alignment_in\n";

TEST(GeometryFile, BadInputNamesTheFileLineAndColumn) {
  const std::string h = kHeader;
  EXPECT_EQ(errorOf("distance_ft,left_vertical_in,right_vertical_in\n0,0,0\n1,0,0\n"),
            "line 1: missing or mixed columns: expected either left_alignment and right_alignment, or alignment and gauge");
  EXPECT_EQ(errorOf("distance_ft,left_vertical_in,right_vertical_in,left_alignment_in,twist_in\n"),
            "line 1, column 5: unknown column \"twist_in\" (expected distance_ft|distance_m, and left_vertical + "
            "right_vertical or surface + cross_level, and left_alignment + right_alignment or alignment + gauge, each "
            "_in (with distance_ft) or _mm (with distance_m))");
  EXPECT_EQ(errorOf("distance_ft,left_vertical_mm,right_vertical_in,left_alignment_in,right_alignment_in\n"),
            "line 1, column 3: mixed units: right_vertical_in in in but left_vertical_mm in mm");
  EXPECT_EQ(errorOf("distance_ft,left_vertical_mm,right_vertical_mm,left_alignment_mm,right_alignment_mm\n0,0,0,0,0\n"),
            "line 1, column 1: mixed units: distance_ft with right_alignment_mm (expected distance_ft with _in, or "
            "distance_m with _mm)");
  EXPECT_EQ(errorOf(h + "0,0,0,0,0\n1,0,0,0,0\n1,0,0,0,0\n"),
            "line 4, column 1 (distance_ft): repeated distance 1 (line 3 has 1): distances must be strictly increasing");
  EXPECT_EQ(errorOf(h + "0,0,0,0,0\n2,0,0,0,0\n1,0,0,0,0\n"),
            "line 4, column 1 (distance_ft): decreasing distance 1 (line 3 has 2): distances must be strictly increasing");
  EXPECT_EQ(errorOf(h + "0,0,0,0,0\n1,0,nan,0,0\n"), "line 3, column 3 (right_vertical_in): expected a finite number, got \"nan\"");
  EXPECT_EQ(errorOf(h + "0,0,0,0,0\n1,0,0.1x,0,0\n"), "line 3, column 3 (right_vertical_in): expected a finite number, got \"0.1x\"");
  EXPECT_EQ(errorOf(h + "0,0,0,0,0\n1,0,0,0\n"), "line 3: expected 5 columns, got 4");
  EXPECT_EQ(errorOf(h + "0,0,0,0,0\n"), "line 2: expected at least 2 rows of data, got 1");
  // a run longer than the file: 100 ft of file, the car spans 45 ft, the run needs 60 ft more
  std::string file = h;
  for (int k = 0; k <= 100; ++k) file += std::to_string(k) + ",0,0,0,0\n";
  EXPECT_EQ(errorOf(file, 60 * 12.0, 40 * units::kInPerSecPerMph),
            "distance: the run needs track from 0 ft (rear axle at t = 0) to 105 ft (leading axle at the end), the file "
            "covers 0 ft to 100 ft (set past_end: smooth to run on smooth track beyond it, or start_ft / a shorter duration)");
  // a spacing too coarse: 1 ft at 5 mph gives V / (2 h) = 3.67 Hz
  EXPECT_EQ(errorOf(file, 10.0, 5 * units::kInPerSecPerMph),
            "spacing: spacing 1 ft is too coarse for 5 mph: the wheels see at most V/(2h) = 3.67 Hz, below 10 Hz "
            "(docs/track.md); use a finer file or a higher speed");
}

TEST(MeasuredTrack, PastTheEndIsSmoothTrackWhenAsked) {
  test::TempDir dir;
  MeasuredSpec spec = specOf(dir, sines({{64.0, 0.5}}, 1.0, 100.0));
  spec.past_end = PastEnd::Smooth;
  WheelBase w;
  w.speed_in_per_s = 30 * units::kInPerSecPerMph;
  const MeasuredTrack t(spec, w, 200 * 12.0);   // no error
  EXPECT_EQ(t.geometry(150 * 12.0).z_left, 0.0);
  EXPECT_NE(t.geometry(50 * 12.0 + 3.0).z_left, 0.0);
}

/// A sweep reads a measured file once (shareMeasuredTracks) and its cases' tracks share it: every
/// copy of the spec builds its track on the one resampled object, without the file (removed
/// here), from two threads at once, and each equals a track that read the file itself bit for bit.
TEST(MeasuredTrack, TracksOfASharedSpecUseTheOneReadAndEqualAFreshRead) {
  test::TempDir dir;
  MeasuredSpec spec = specOf(dir, sines({{1.25, 0.3}, {64.0, 0.5}}, 0.25, 2048.0));
  spec.spacing_in = 12.0;   // resampled and low-passed: the costly steps are shared too
  const MeasuredTrack fresh(spec, WheelBase{}, 0.0);
  TrackSpec shared;
  shared.measured.push_back(spec);
  shareMeasuredTracks(shared);
  const std::shared_ptr<const SampledTrack> once = shared.measured[0].resampled;
  ASSERT_TRUE(once);
  shareMeasuredTracks(shared);   // already read: kept
  EXPECT_EQ(shared.measured[0].resampled, once);
  std::remove(spec.file.c_str());
  std::vector<double> a(4000), b(4000);
  auto build = [&](std::vector<double>& out) {
    const TrackSpec copy = shared;   // as each sweep case's scenario
    const MeasuredTrack t(copy.measured[0], WheelBase{}, 0.0);
    EXPECT_EQ(&t.samples(), once.get());
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = t.geometry(0.5 * 12.0 * double(k) + 0.37).z_left;
  };
  std::thread other([&] { build(b); });
  build(a);
  other.join();
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double expected = fresh.geometry(0.5 * 12.0 * double(k) + 0.37).z_left;
    ASSERT_EQ(a[k], expected) << k;
    ASSERT_EQ(b[k], expected) << k;
  }
  spec.resampled.reset();   // not shared: the file is read again, and it is gone
  EXPECT_THROW(MeasuredTrack(spec, WheelBase{}, 0.0), Error);
}

/// The rocking case's track written as a geometry file (0.25 in spacing) and run from it:
/// the same run as the built-in rocking case to the file's interpolation error.
TEST(MeasuredTrack, ARunOnTheMeasuredFileFormOfTheRockingCaseEqualsTheBuiltInCase) {
  auto c = test_support::loadShipped("rocking");
  c.scenario.duration_s = 4.0;
  const double V = c.scenario.speed_mph * units::kInPerSecPerMph;
  const Track builtin(c.scenario.track, c.vehicle, V, V * c.scenario.duration_s);
  const double from = -builtin.wheels().span_in() - 24.0, to = V * c.scenario.duration_s + 24.0, h = 0.25;
  std::vector<double> s;
  std::array<std::vector<double>, 4> ch;
  for (double x = from; x <= to; x += h) {
    s.push_back(x);
    const RailPoint p = builtin.geometry(x);
    ch[0].push_back(p.z_left);
    ch[1].push_back(p.z_right);
    ch[2].push_back(p.y_left);
    ch[3].push_back(p.y_right);
  }
  test::TempDir dir;
  writeGeometryFile(dir.file("rocking.csv"), s, ch, 12);
  test::writeText(dir.file("rocking_measured.yaml"),
                  "schema: railcar-track-1\nname: rocking_measured\ntrack:\n  source: measured\n  file: rocking.csv\n"
                  "  start_ft: 0\n");
  auto m = c;
  m.scenario.track = loadTrackSpec(dir.file("rocking_measured.yaml"), tracksDirectory());
  ASSERT_EQ(m.scenario.track.measured.size(), 1u);
  auto run = [](const test_support::ShippedCase& k) {
    auto e = makeEngine("closedform", k.vehicle, k.scenario);
    return simulate(*e, k.scenario, IntegratorOptions{}).series;
  };
  const TimeSeries a = run(c), b = run(m);
  ASSERT_EQ(a.size(), b.size());
  for (const char* name : {"carbody_roll_deg", "centerplate_front_lb", "wheels_front_left_lb"}) {
    const std::vector<double> x = a.column(name), y = b.column(name);
    double lo = x[0], hi = x[0], diff = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      lo = std::min(lo, x[i]);
      hi = std::max(hi, x[i]);
      diff = std::max(diff, std::fabs(x[i] - y[i]));
    }
    EXPECT_LT(diff, 2e-3 * (hi - lo)) << name << ": max difference " << diff << " of a range " << hi - lo;
  }
}

}  // namespace
}  // namespace railcar
