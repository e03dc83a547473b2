// Spectra against signals whose answer is known: sinusoids (on and off the FFT bins),
// sums of sinusoids, white noise, Parseval, and the paper's DFSRIE recursion.
#include "analysis/Spectrum.h"

#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/Error.h"

namespace railcar::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> sines(std::size_t n, double fs, const std::vector<std::array<double, 3>>& comps,
                          double offset = 0.0) {
  std::vector<double> x(n, offset);
  for (std::size_t j = 0; j < n; ++j) {
    const double t = static_cast<double>(j) / fs;
    for (const auto& c : comps) x[j] += c[0] * std::sin(2.0 * kPi * c[1] * t + c[2]);   // A, f, phase
  }
  return x;
}

double variance(const std::vector<double>& x) {
  const double m = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size());
}

std::size_t binOf(const AmplitudeSpectrum& s, double f) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < s.frequency_hz.size(); ++i)
    if (std::fabs(s.frequency_hz[i] - f) < std::fabs(s.frequency_hz[k] - f)) k = i;
  return k;
}

TEST(Spectrum, SinusoidOnABinReadsItsAmplitudeAndFrequency) {
  const double fs = 200.0;
  const auto x = sines(4000, fs, {{0.7, 2.5, 0.3}}, 5.0);   // df = 0.05 Hz: 2.5 Hz is bin 50
  const auto s = amplitudeSpectrum(x, fs);
  ASSERT_EQ(s.frequency_hz.size(), 2001u);
  EXPECT_DOUBLE_EQ(s.frequency_hz[50], 2.5);
  EXPECT_NEAR(s.amplitude[50], 0.7, 1e-9);
  EXPECT_NEAR(s.amplitude[0], 0.0, 1e-9);   // the mean (5.0) is removed
  const auto d = dominantComponent(x, fs);
  EXPECT_NEAR(d.frequency_hz, 2.5, 1e-6);
  EXPECT_NEAR(d.amplitude, 0.7, 1e-6);
}

TEST(Spectrum, SinusoidBetweenBinsIsRefined) {
  // 2.537 Hz falls 0.74 bin off bin 50: the Hann bin reads up to 15% low (scalloping);
  // the refined dominant component recovers amplitude and frequency.
  const double fs = 200.0;
  const auto x = sines(4000, fs, {{0.7, 2.537, 1.1}});
  const auto d = dominantComponent(x, fs);
  EXPECT_NEAR(d.frequency_hz, 2.537, 1e-4);
  EXPECT_NEAR(d.amplitude, 0.7, 0.7e-3);
}

TEST(Spectrum, SumOfSinusoidsGivesEachAmplitude) {
  const double fs = 200.0;   // 40 s: df = 0.025 Hz, every component on a bin
  const auto x = sines(8000, fs, {{1.0, 0.65, 0.0}, {0.3, 2.0, 1.0}, {0.1, 7.3, 2.0}});
  const auto s = amplitudeSpectrum(x, fs);
  EXPECT_NEAR(s.amplitude[binOf(s, 0.65)], 1.0, 1e-9);
  EXPECT_NEAR(s.amplitude[binOf(s, 2.0)], 0.3, 1e-9);
  EXPECT_NEAR(s.amplitude[binOf(s, 7.3)], 0.1, 1e-9);
  EXPECT_NEAR(s.amplitude[binOf(s, 5.0)], 0.0, 1e-9);   // nothing elsewhere (periodic Hann, on-bin)
  const auto d = dominantComponent(x, fs);
  EXPECT_NEAR(d.frequency_hz, 0.65, 1e-6);
  EXPECT_NEAR(d.amplitude, 1.0, 1e-6);
}

TEST(Spectrum, ParsevalPsdIntegralEqualsVariance) {
  const double fs = 100.0;
  // deterministic: 3 sines with an integer number of cycles in each 10 s segment: exact
  // to rounding (1e-9 relative)
  const auto x = sines(6000, fs, {{1.0, 0.7, 0.2}, {0.4, 3.1, 0.5}, {0.2, 11.0, 0.9}}, 2.0);
  const auto p = welchPsd(x, fs, 1000);
  EXPECT_EQ(p.segments, 11u);
  EXPECT_DOUBLE_EQ(p.resolution_hz, 0.1);
  EXPECT_NEAR(totalRms(p) * totalRms(p), variance(x), 1e-9 * variance(x));
  // random: a statistical estimate; 2% for 2^16 samples and the default segment
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> y(65536);
  for (double& v : y) v = g(rng);
  const auto q = welchPsd(y, fs);
  EXPECT_EQ(q.segment_samples, defaultSegmentSamples(y.size()));
  EXPECT_EQ(q.segments, 4u);
  EXPECT_NEAR(totalRms(q) * totalRms(q), variance(y), 0.02 * variance(y));
}

TEST(Spectrum, WhiteNoiseHasAFlatPsdAtTwoSigmaSquaredOverFs) {
  const double fs = 100.0, sigma = 0.5;
  std::mt19937_64 rng(20260101);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> x(1 << 16);
  for (double& v : x) v = g(rng);
  const auto p = welchPsd(x, fs, 1024);   // 127 segments
  const double level = 2.0 * sigma * sigma / fs;   // one-sided: variance spread over 0..fs/2
  double mean = 0.0;
  std::size_t outside = 0;
  const std::size_t bins = p.density.size() - 2;   // DC and Nyquist carry half the level
  for (std::size_t k = 1; k + 1 < p.density.size(); ++k) {
    mean += p.density[k];
    if (std::fabs(p.density[k] / level - 1.0) > 0.25) ++outside;   // > 3.5 standard deviations
  }
  mean /= static_cast<double>(bins);
  EXPECT_NEAR(mean / level, 1.0, 0.02);
  EXPECT_LE(outside, bins / 100);
  // flat: the lower and upper halves agree
  double lo = 0.0, hi = 0.0;
  for (std::size_t k = 1; k < bins / 2; ++k) lo += p.density[k];
  for (std::size_t k = bins / 2; k < 2 * (bins / 2) - 1; ++k) hi += p.density[k];
  EXPECT_NEAR(lo / hi, 1.0, 0.03);
}

TEST(Spectrum, BandRmsOfASinusoidIsAOverRootTwo) {
  const double fs = 200.0;
  const auto x = sines(6000, fs, {{1.2, 5.0, 0.0}, {0.5, 20.0, 0.4}});
  const auto p = welchPsd(x, fs);
  EXPECT_NEAR(bandRms(p, 3.0, 7.0), 1.2 / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(bandRms(p, 15.0, 25.0), 0.5 / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(totalRms(p), std::sqrt(1.44 / 2 + 0.25 / 2), 1e-3);
  EXPECT_THROW(bandRms(p, 7.0, 3.0), Error);
  EXPECT_THROW(bandRms(p, -1.0, 3.0), Error);
  EXPECT_THROW(bandRms(p, 5.01, 5.02), Error);   // no bin inside
}

/// The listing's DFSRIE (App. B), transcribed: Goertzel's recursion per harmonic.
void dfsrie(const std::vector<double>& y, int nh, std::vector<double>& a, std::vector<double>& b) {
  const int np = static_cast<int>(y.size());
  const int nnh = std::min(nh, np / 2);
  double sp = 0.0, cp = 1.0;
  const double rn = 2.0 / np, arg = rn * kPi, c = std::cos(arg), s = std::sin(arg);
  a.assign(nnh + 1, 0.0);
  b.assign(nnh + 1, 0.0);
  for (int k = 1; k <= nnh; ++k) {
    const double xx = c * cp - s * sp;   // cos/sin of k * 2 pi / NP by rotation
    sp = c * sp + s * cp;
    cp = xx;
    double u = 0.0, v = 0.0;
    for (int i = 2; i <= np; ++i) {
      const int j = np - i + 2;
      const double w = y[j - 1] + 2.0 * cp * v - u;
      u = v;
      v = w;
    }
    a[k] = rn * (y[0] + cp * v - u);
    b[k] = rn * sp * v;
  }
}

TEST(Spectrum, FourierSeriesOfOnePeriodGivesTheHarmonics) {
  const double tau = 4.5;
  const std::size_t np = 201;   // FREQ's NP = 201 points, PERIOD = 4.5 s
  std::vector<double> y(np);
  for (std::size_t j = 0; j < np; ++j) {
    const double t = tau * static_cast<double>(j) / np;
    y[j] = 0.2 + 0.5 * std::cos(2 * kPi * 2 * t / tau) + 0.314 * std::sin(2 * kPi * 3 * t / tau);
  }
  const auto f = fourierSeries(y, tau, 100);
  ASSERT_EQ(f.frequency_hz.size(), 100u);
  EXPECT_NEAR(0.5 * f.a0, 0.2, 1e-12);
  EXPECT_NEAR(f.frequency_hz[1], 2.0 / tau, 1e-12);
  EXPECT_NEAR(f.a[1], 0.5, 1e-12);
  EXPECT_NEAR(f.b[1], 0.0, 1e-12);
  EXPECT_NEAR(f.b[2], 0.314, 1e-12);
  EXPECT_NEAR(f.amplitude[2], 0.314, 1e-12);
  EXPECT_NEAR(f.psd[2], 0.314 * 0.314 * tau, 1e-12);   // the paper's amplitude^2 / df
  EXPECT_NEAR(f.amplitude[0], 0.0, 1e-12);
  // the same numbers as the listing's recursion, on an arbitrary signal
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& v : y) v = u(rng);
  std::vector<double> a, b;
  dfsrie(y, 100, a, b);
  const auto g = fourierSeries(y, tau, 100);
  for (std::size_t k = 1; k <= 100; ++k) {
    EXPECT_NEAR(g.a[k - 1], a[k], 1e-11) << k;
    EXPECT_NEAR(g.b[k - 1], b[k], 1e-11) << k;
  }
}

TEST(Spectrum, FourierSeriesOfAPeriodOfARecord) {
  // a record at 200 Hz; the period [2, 6.5) s holds 900 samples
  const double fs = 200.0, tau = 4.5;
  std::vector<double> t(3000), x(3000);
  for (std::size_t j = 0; j < t.size(); ++j) {
    t[j] = static_cast<double>(j) / fs;
    x[j] = 0.314 * std::sin(2 * kPi * 3.0 / tau * t[j] + 0.4) + 0.05 * std::cos(2 * kPi * 9.0 / tau * t[j]);
  }
  const auto f = fourierSeriesOfPeriod(t, x, 2.0, tau);
  EXPECT_EQ(f.samples, 900u);
  EXPECT_NEAR(f.frequency_hz[2], 3.0 / tau, 1e-12);
  EXPECT_NEAR(f.amplitude[2], 0.314, 1e-9);
  EXPECT_NEAR(f.amplitude[8], 0.05, 1e-9);
  EXPECT_NEAR(f.amplitude[4], 0.0, 1e-9);
  EXPECT_THROW(fourierSeriesOfPeriod(t, x, 12.0, tau), Error);   // does not fit
}

TEST(Spectrum, BadArgumentsThrow) {
  EXPECT_THROW(amplitudeSpectrum({1.0, 2.0, 3.0}, 10.0), Error);
  EXPECT_THROW(amplitudeSpectrum({1, 2, 3, 4, 5}, 0.0), Error);
  EXPECT_THROW(welchPsd(std::vector<double>(100, 1.0), 10.0, 200), Error);
  EXPECT_THROW(welchPsd(std::vector<double>(100, 1.0), 10.0, 4), Error);
  EXPECT_THROW(fourierSeries({1.0, 2.0}, 1.0), Error);
}

TEST(Spectrum, ChannelUnits) {
  EXPECT_EQ(channelUnit("freight_lateral_accel_g"), "g");
  EXPECT_EQ(channelUnit("carbody_roll_deg"), "deg");
  EXPECT_EQ(channelUnit("carbody_lateral_in"), "in");
  EXPECT_EQ(channelUnit("centerplate_front_lb"), "lb");
  EXPECT_EQ(channelUnit("energy_kinetic_in_lb"), "in lb");
  EXPECT_EQ(channelUnit("gib_front_left_closed"), "1");
}

}  // namespace
}  // namespace railcar::analysis
