#include "track/RandomTrack.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

#include "core/Error.h"
#include "core/FftwPlannerLock.h"
#include "core/Units.h"
#include "track/FraSpectrum.h"
#include "track/Perturbation.h"

namespace railcar {

namespace {
constexpr double kMPerIn = 0.0254;
constexpr double kCmPerIn = 2.54;
}  // namespace

SampledTrack synthesizeRandomTrack(const RandomSpec& spec) {
  fraClass(spec.fra_class);   // throws for a bad class
  RAILCAR_CHECK(spec.min_wavelength_in > 0.0 && spec.max_wavelength_in > spec.min_wavelength_in, "random track",
                "the wavelength band must satisfy 0 < min_wavelength < max_wavelength");
  RAILCAR_CHECK(spec.period_in >= spec.max_wavelength_in, "random track",
                "period_ft must be at least max_wavelength_ft");
  // an even number M of samples at most min_wavelength / 8 apart, exactly one period
  std::size_t M = static_cast<std::size_t>(std::ceil(spec.period_in / (spec.min_wavelength_in / 8.0)));
  M += M % 2;
  const double h = spec.period_in / double(M);
  RAILCAR_CHECK(M <= (std::size_t(1) << 27), "random track",
                "period_ft / (min_wavelength_ft / 8) must not exceed 2^27 samples");
  const std::size_t n = M + 1;   // one period, the last sample equal to the first
  const double pi = units::kPi;
  const double L_m = double(M) * h * kMPerIn;
  const double dW = 2.0 * pi / L_m;
  const RandomChannel order[4] = {RandomChannel::Surface, RandomChannel::CrossLevel, RandomChannel::Alignment,
                                  RandomChannel::Gauge};
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * pi);
  std::vector<std::complex<double>> X(M / 2 + 1);
  std::vector<double> x(M);
  std::array<std::vector<double>, 4> ch;
  for (int c = 0; c < 4; ++c) ch[c].assign(n, 0.0);
  for (RandomChannel channel : order) {
    const bool on = std::find(spec.channels.begin(), spec.channels.end(), channel) != spec.channels.end();
    std::fill(X.begin(), X.end(), std::complex<double>(0.0, 0.0));
    for (std::size_t k = 1; k < M / 2; ++k) {
      const double theta = phase(rng);
      const double lambda_in = double(M) * h / double(k);
      if (lambda_in < spec.min_wavelength_in || lambda_in > spec.max_wavelength_in) continue;
      const double W = dW * double(k);
      const double a_in = std::sqrt(2.0 * fraPsd_cm2_per_rad_per_m(channel, spec.fra_class, W) * dW) / kCmPerIn;
      X[k] = 0.5 * spec.scale * a_in * std::polar(1.0, theta);
    }
    if (!on) continue;
    fftw_plan p;
    {
      std::lock_guard<std::mutex> lock(fftwPlannerMutex());   // core/FftwPlannerLock.h
      p = fftw_plan_dft_c2r_1d(int(M), reinterpret_cast<fftw_complex*>(X.data()), x.data(), FFTW_ESTIMATE);
    }
    fftw_execute(p);
    {
      std::lock_guard<std::mutex> lock(fftwPlannerMutex());
      fftw_destroy_plan(p);
    }
    const TrackChannel target = channel == RandomChannel::Surface      ? TrackChannel::Surface
                                : channel == RandomChannel::CrossLevel ? TrackChannel::CrossLevel
                                : channel == RandomChannel::Alignment  ? TrackChannel::Alignment
                                                                       : TrackChannel::Gauge;
    for (std::size_t j = 0; j < n; ++j) {
      RailPoint q;
      addToChannel(target, x[j % M], 0.0, q);
      ch[0][j] += q.z_left;
      ch[1][j] += q.z_right;
      ch[2][j] += q.y_left;
      ch[3][j] += q.y_right;
    }
  }
  return SampledTrack(0.0, h, std::move(ch), SampledTrack::Outside::Periodic);
}

RandomTrack::RandomTrack(const RandomSpec& spec, const WheelBase& wheels)
    : ProfileSource(wheels), track_(synthesizeRandomTrack(spec)) {}

}  // namespace railcar
