#include "analysis/ShockResponseSpectrum.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis/SdofResponse.h"
#include "analysis/MessageNumber.h"
#include "core/Error.h"
#include "core/InputSpelling.h"
#include "core/Units.h"

namespace railcar::analysis {

double srsPeakSamplingError(double fn_max_hz, double fs_hz) { return 1.0 - std::cos(units::kPi * fn_max_hz / fs_hz); }

std::string srsSampleRateWarning(double fn_max_hz, double fs_hz) {
  if (fs_hz >= kSrsWarnSamplesPerCycle * fn_max_hz) return "";
  return "the sample rate " + messageNumber(fs_hz) + " Hz is below 10 x the highest natural frequency " + messageNumber(fn_max_hz) +
         " Hz: sampled SRS peaks there may be up to " + messageNumber(100.0 * srsPeakSamplingError(fn_max_hz, fs_hz)) +
         "% low (1 - cos(pi fn / fs)); use a smaller output interval or a lower " + spellInput("f_max_hz");
}

ShockResponseSpectrum shockResponseSpectrum(const std::vector<double>& x, double fs_hz,
                                            const std::vector<double>& frequency_hz, double q) {
  if (x.size() < 2) throw Error("SRS: needs at least 2 samples, got " + std::to_string(x.size()));
  if (frequency_hz.empty()) throw Error("SRS: no natural frequency given");
  const double fmax = *std::max_element(frequency_hz.begin(), frequency_hz.end());
  if (fs_hz < kSrsMinSamplesPerCycle * fmax)
    throw Error("SRS: the sample rate " + messageNumber(fs_hz) + " Hz is below 4 x the highest natural frequency " + messageNumber(fmax) +
                " Hz (rule: fs >= 4 fn_max, sampled peaks otherwise up to 29% low; fs >= 10 fn_max for 5%)");
  ShockResponseSpectrum s;
  s.q = q;
  s.frequency_hz = frequency_hz;
  for (double fn : frequency_hz) {
    const std::vector<double> y = smallwoodAbsoluteAcceleration(x, fs_hz, fn, q);
    const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
    const double pos = std::max(0.0, *hi), neg = std::max(0.0, -*lo);
    s.positive.push_back(pos);
    s.negative.push_back(neg);
    s.maximax.push_back(std::max(pos, neg));
  }
  return s;
}

}  // namespace railcar::analysis
