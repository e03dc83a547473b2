#include "analysis/Spectrum.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <mutex>
#include <numeric>
#include <sstream>

#include "core/Error.h"
#include "core/FftwPlannerLock.h"

namespace railcar::analysis {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Real-to-complex DFT of `in` (size N): X_k, k = 0 .. N/2. FFTW's planner is not
/// thread-safe, so planning and destruction are serialized (core/FftwPlannerLock.h).
std::vector<std::complex<double>> realDft(const std::vector<double>& in) {
  std::mutex& planner_mutex = fftwPlannerMutex();
  const int n = static_cast<int>(in.size());
  const int m = n / 2 + 1;
  double* buf = fftw_alloc_real(static_cast<std::size_t>(n));
  fftw_complex* out = fftw_alloc_complex(static_cast<std::size_t>(m));
  if (buf == nullptr || out == nullptr) {
    fftw_free(buf);
    fftw_free(out);
    throw Error("spectrum: out of memory for an FFT of " + std::to_string(n) + " points");
  }
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(planner_mutex);
    plan = fftw_plan_dft_r2c_1d(n, buf, out, FFTW_ESTIMATE);
  }
  std::copy(in.begin(), in.end(), buf);
  fftw_execute(plan);
  std::vector<std::complex<double>> X(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) X[k] = {out[k][0], out[k][1]};
  {
    std::lock_guard<std::mutex> lock(planner_mutex);
    fftw_destroy_plan(plan);
  }
  fftw_free(buf);
  fftw_free(out);
  return X;
}

/// Periodic ("DFT-even") Hann window of length n: w_j = 0.5 (1 - cos(2 pi j / n)).
std::vector<double> hann(std::size_t n) {
  std::vector<double> w(n);
  for (std::size_t j = 0; j < n; ++j) w[j] = 0.5 * (1.0 - std::cos(2.0 * kPi * j / static_cast<double>(n)));
  return w;
}

double mean(const std::vector<double>& x, std::size_t begin, std::size_t count) {
  double s = 0.0;
  for (std::size_t i = begin; i < begin + count; ++i) s += x[i];
  return s / static_cast<double>(count);
}

void checkRate(double fs_hz, const char* what) {
  if (!(fs_hz > 0.0) || !std::isfinite(fs_hz))
    throw Error(std::string(what) + ": the sample rate must be positive and finite, got " + num(fs_hz) + " Hz");
}

void checkFinite(const std::vector<double>& x, const char* what) {
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw Error(std::string(what) + ": sample " + std::to_string(i) + " is not finite");
}

}  // namespace

AmplitudeSpectrum amplitudeSpectrum(const std::vector<double>& x, double fs_hz) {
  checkRate(fs_hz, "amplitude spectrum");
  checkFinite(x, "amplitude spectrum");
  const std::size_t n = x.size();
  if (n < 4) throw Error("amplitude spectrum: needs at least 4 samples, got " + std::to_string(n));
  const std::vector<double> w = hann(n);
  const double mu = mean(x, 0, n);
  std::vector<double> xw(n);
  for (std::size_t j = 0; j < n; ++j) xw[j] = w[j] * (x[j] - mu);
  const double sum_w = std::accumulate(w.begin(), w.end(), 0.0);
  const auto X = realDft(xw);
  AmplitudeSpectrum s;
  s.frequency_hz.resize(X.size());
  s.amplitude.resize(X.size());
  for (std::size_t k = 0; k < X.size(); ++k) {
    s.frequency_hz[k] = static_cast<double>(k) * fs_hz / static_cast<double>(n);
    const bool single = k == 0 || (n % 2 == 0 && k == n / 2);
    s.amplitude[k] = (single ? 1.0 : 2.0) * std::abs(X[k]) / sum_w;
  }
  return s;
}

Component dominantComponent(const std::vector<double>& x, double fs_hz) {
  const AmplitudeSpectrum s = amplitudeSpectrum(x, fs_hz);
  std::size_t kmax = 1;
  for (std::size_t k = 1; k < s.amplitude.size(); ++k)
    if (s.amplitude[k] > s.amplitude[kmax]) kmax = k;
  const std::size_t n = x.size();
  const double df = fs_hz / static_cast<double>(n);
  const std::vector<double> w = hann(n);
  const double mu = mean(x, 0, n);
  const double sum_w = std::accumulate(w.begin(), w.end(), 0.0);
  // |windowed DTFT| at f, as an amplitude (2 |X(f)| / sum w)
  auto amp = [&](double f) {
    std::complex<double> acc = 0.0;
    const double dphi = -2.0 * kPi * f / fs_hz;
    for (std::size_t j = 0; j < n; ++j) acc += w[j] * (x[j] - mu) * std::polar(1.0, dphi * static_cast<double>(j));
    return 2.0 * std::abs(acc) / sum_w;
  };
  double lo = std::max(0.0, s.frequency_hz[kmax] - df);
  double hi = std::min(0.5 * fs_hz, s.frequency_hz[kmax] + df);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = hi - g * (hi - lo), d = lo + g * (hi - lo);
  double fc = amp(c), fd = amp(d);
  for (int it = 0; it < 60 && hi - lo > 1e-9 * df; ++it) {
    if (fc > fd) {
      hi = d;
      d = c;
      fd = fc;
      c = hi - g * (hi - lo);
      fc = amp(c);
    } else {
      lo = c;
      c = d;
      fc = fd;
      d = lo + g * (hi - lo);
      fd = amp(d);
    }
  }
  Component best{0.5 * (lo + hi), amp(0.5 * (lo + hi))};
  // never report less than the bin itself (e.g. a peak at the edge of the search interval)
  if (s.amplitude[kmax] > best.amplitude) best = {s.frequency_hz[kmax], s.amplitude[kmax]};
  return best;
}

std::size_t defaultSegmentSamples(std::size_t n) {
  const std::size_t l = 2 * n / 5;
  return std::min(n, std::max<std::size_t>(l, 8));
}

Psd welchPsd(const std::vector<double>& x, double fs_hz, std::size_t segment_samples) {
  checkRate(fs_hz, "PSD");
  checkFinite(x, "PSD");
  const std::size_t n = x.size();
  const std::size_t l = segment_samples == 0 ? defaultSegmentSamples(n) : segment_samples;
  if (l < 8) throw Error("PSD: a segment needs at least 8 samples, got " + std::to_string(l));
  if (l > n)
    throw Error("PSD: the segment (" + std::to_string(l) + " samples) is longer than the record (" +
                std::to_string(n) + " samples)");
  const std::size_t step = std::max<std::size_t>(1, l / 2);
  const std::vector<double> w = hann(l);
  double sum_w2 = 0.0;
  for (double v : w) sum_w2 += v * v;
  Psd p;
  p.segment_samples = l;
  p.resolution_hz = fs_hz / static_cast<double>(l);
  const std::size_t m = l / 2 + 1;
  p.frequency_hz.resize(m);
  p.density.assign(m, 0.0);
  for (std::size_t k = 0; k < m; ++k) p.frequency_hz[k] = static_cast<double>(k) * p.resolution_hz;
  std::vector<double> seg(l);
  for (std::size_t start = 0; start + l <= n; start += step) {
    const double mu = mean(x, start, l);
    for (std::size_t j = 0; j < l; ++j) seg[j] = w[j] * (x[start + j] - mu);
    const auto X = realDft(seg);
    for (std::size_t k = 0; k < m; ++k) {
      const bool single = k == 0 || (l % 2 == 0 && k == l / 2);
      p.density[k] += (single ? 1.0 : 2.0) * std::norm(X[k]) / (fs_hz * sum_w2);
    }
    ++p.segments;
  }
  for (double& v : p.density) v /= static_cast<double>(p.segments);
  return p;
}

double bandRms(const Psd& psd, double lo_hz, double hi_hz) {
  if (!(lo_hz >= 0.0) || !(hi_hz > lo_hz))
    throw Error("band RMS: the band must satisfy 0 <= LO < HI, got " + num(lo_hz) + ":" + num(hi_hz) + " Hz");
  double s = 0.0;
  std::size_t bins = 0;
  for (std::size_t k = 0; k < psd.frequency_hz.size(); ++k)
    if (psd.frequency_hz[k] >= lo_hz && psd.frequency_hz[k] <= hi_hz) {
      s += psd.density[k] * psd.resolution_hz;
      ++bins;
    }
  if (bins == 0)
    throw Error("band RMS: no PSD bin between " + num(lo_hz) + " and " + num(hi_hz) + " Hz (resolution " +
                num(psd.resolution_hz) + " Hz)");
  return std::sqrt(s);
}

double totalRms(const Psd& psd) {
  double s = 0.0;
  for (double v : psd.density) s += v * psd.resolution_hz;
  return std::sqrt(s);
}

FourierSeries fourierSeries(const std::vector<double>& y, double period_s, std::size_t max_harmonics) {
  checkFinite(y, "Fourier series");
  if (!(period_s > 0.0) || !std::isfinite(period_s))
    throw Error("Fourier series: the period must be positive, got " + num(period_s) + " s");
  const std::size_t np = y.size();
  if (np < 4) throw Error("Fourier series: needs at least 4 samples in the period, got " + std::to_string(np));
  const std::size_t nh = max_harmonics == 0 ? np / 2 : std::min(max_harmonics, np / 2);
  const auto X = realDft(y);   // X_k = sum y_j exp(-2 pi i k j / NP)
  const double rn = 2.0 / static_cast<double>(np);
  FourierSeries f;
  f.period_s = period_s;
  f.samples = np;
  f.a0 = rn * X[0].real();
  const double df = 1.0 / period_s;
  for (std::size_t k = 1; k <= nh; ++k) {
    const double a = rn * X[k].real();
    const double b = -rn * X[k].imag();   // sum y_j sin(2 pi k j / NP) = -Im X_k
    const double amp = std::hypot(a, b);
    f.frequency_hz.push_back(static_cast<double>(k) * df);
    f.a.push_back(a);
    f.b.push_back(b);
    f.amplitude.push_back(amp);
    f.psd.push_back(amp * amp / df);
  }
  return f;
}

FourierSeries fourierSeriesOfPeriod(const std::vector<double>& t, const std::vector<double>& x, double t0_s,
                                    double period_s, std::size_t max_harmonics) {
  if (t.size() != x.size() || t.size() < 2)
    throw Error("Fourier series: needs a time and a signal vector of the same length (at least 2)");
  if (!(period_s > 0.0))
    throw Error("Fourier series: the period must be positive, got " + num(period_s) + " s");
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  const double t_end = t0_s + period_s;
  // the period [t0, t0 + tau) needs samples up to t0 + tau - dt; allow rounding of the times
  if (t0_s < t.front() - 1e-9 * dt || t_end - dt > t.back() + 1e-6 * dt)
    throw Error("Fourier series: the period [" + num(t0_s) + ", " + num(t_end) + ") s is not inside the record [" +
                num(t.front()) + ", " + num(t.back()) + "] s");
  const auto np = static_cast<std::size_t>(std::llround(period_s / dt));
  if (np < 4) throw Error("Fourier series: the period holds fewer than 4 samples (" + num(period_s) + " s)");
  std::vector<double> y(np);
  std::size_t i = 0;
  for (std::size_t j = 0; j < np; ++j) {
    const double tj = t0_s + period_s * static_cast<double>(j) / static_cast<double>(np);
    while (i + 2 < t.size() && t[i + 1] <= tj) ++i;
    const double u = std::clamp((tj - t[i]) / (t[i + 1] - t[i]), 0.0, 1.0);
    y[j] = x[i] + u * (x[i + 1] - x[i]);
  }
  return fourierSeries(y, period_s, max_harmonics);
}

std::string channelUnit(const std::string& c) {
  auto ends = [&](const std::string& s) { return c.size() >= s.size() && c.compare(c.size() - s.size(), s.size(), s) == 0; };
  if (c == "time_s") return "s";
  if (ends("_accel_g")) return "g";
  if (ends("_in_lb")) return "in lb";
  if (ends("_in")) return "in";
  if (ends("_deg")) return "deg";
  if (ends("_lb")) return "lb";
  if (ends("_closed") || ends("_solid")) return "1";
  return "";
}

}  // namespace railcar::analysis
