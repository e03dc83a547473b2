#include "track/SpectralFilter.h"

#include <fftw3.h>

#include <cmath>
#include <complex>

#include "core/Error.h"
#include "core/FftwPlannerLock.h"
#include "core/Units.h"

namespace railcar {

double cosineTaper(double x, double a, double b) {
  if (x <= a) return 1.0;
  if (x >= b) return 0.0;
  const double c = std::cos(0.5 * units::kPi * (x - a) / (b - a));
  return c * c;
}

void zeroPhaseFilter(std::vector<double>& x, double h, const std::function<double(double)>& gain, bool keep_trend) {
  const std::size_t n = x.size();
  RAILCAR_CHECK(n >= 4, "track filter", "needs at least 4 samples");
  const double x0 = x.front(), slope = (x.back() - x.front()) / double(n - 1);
  for (std::size_t j = 0; j < n; ++j) x[j] -= x0 + slope * double(j);
  std::vector<std::complex<double>> X(n / 2 + 1);
  fftw_plan fwd, inv;
  {
    std::lock_guard<std::mutex> lock(fftwPlannerMutex());   // core/FftwPlannerLock.h
    fwd = fftw_plan_dft_r2c_1d(int(n), x.data(), reinterpret_cast<fftw_complex*>(X.data()), FFTW_ESTIMATE);
    inv = fftw_plan_dft_c2r_1d(int(n), reinterpret_cast<fftw_complex*>(X.data()), x.data(), FFTW_ESTIMATE);
  }
  fftw_execute(fwd);
  for (std::size_t k = 0; k < X.size(); ++k) X[k] *= gain(double(k) / (double(n) * h)) / double(n);
  fftw_execute(inv);
  {
    std::lock_guard<std::mutex> lock(fftwPlannerMutex());
    fftw_destroy_plan(fwd);
    fftw_destroy_plan(inv);
  }
  if (keep_trend)
    for (std::size_t j = 0; j < n; ++j) x[j] += x0 + slope * double(j);
}

}  // namespace railcar
