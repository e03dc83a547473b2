#include "track/MeasuredTrack.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/Units.h"
#include "core/YamlReader.h"
#include "track/GeometryFile.h"
#include "track/SpectralFilter.h"

namespace railcar {

namespace {
std::string ft(double in) { return yaml::formatNumber(std::round(in / 12.0 * 1000.0) / 1000.0) + " ft"; }
}  // namespace

SampledTrack resampleGeometry(const GeometryData& g, double spacing_in, double band_min_in, double band_max_in,
                              SampledTrack::Outside outside) {
  const std::size_t n = g.s_in.size();
  std::vector<double> d(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) d[k] = g.s_in[k + 1] - g.s_in[k];
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  const double h0 = d[d.size() / 2];
  const double s0 = g.s_in.front(), length = g.s_in.back() - s0;
  const std::size_t n0 = static_cast<std::size_t>(std::floor(length / h0 + 1e-9)) + 1;
  // 1. linear interpolation at h0
  std::array<std::vector<double>, 4> ch;
  for (int c = 0; c < 4; ++c) ch[c].resize(n0);
  std::size_t j = 0;
  for (std::size_t k = 0; k < n0; ++k) {
    const double s = s0 + h0 * double(k);
    while (j + 2 < n && g.s_in[j + 1] <= s) ++j;
    const double w = std::clamp((s - g.s_in[j]) / (g.s_in[j + 1] - g.s_in[j]), 0.0, 1.0);
    for (int c = 0; c < 4; ++c) {
      const std::vector<double>& y = g.channels[c];
      ch[c][k] = w == 0.0 ? y[j] : (w == 1.0 ? y[j + 1] : y[j] + w * (y[j + 1] - y[j]));
    }
  }
  const double h = spacing_in > 0.0 ? spacing_in : h0;
  const bool lowpass = h > h0 * (1.0 + 1e-9);
  const bool bandpass = band_min_in > 0.0 && band_max_in > band_min_in;
  if ((lowpass || bandpass) && n0 >= 4) {
    const double k_nyq = 0.5 / h;
    auto gain = [&](double k) {
      double gk = 1.0;
      if (lowpass) gk *= cosineTaper(k, 0.8 * k_nyq, k_nyq);
      if (bandpass) {
        const double lo = 1.0 / band_max_in, hi = 1.0 / band_min_in;
        gk *= cosineTaper(k, hi, 1.25 * hi);
        gk *= 1.0 - cosineTaper(k, 0.8 * lo, lo);
      }
      return gk;
    };
    for (int c = 0; c < 4; ++c) zeroPhaseFilter(ch[c], h0, gain, /*keep_trend=*/!bandpass);
  }
  SampledTrack fine(s0, h0, ch, SampledTrack::Outside::Clamp);
  if (!(std::fabs(h - h0) > 1e-9 * h0)) return SampledTrack(s0, h0, std::move(ch), outside);
  const std::size_t m = static_cast<std::size_t>(std::floor(length / h + 1e-9)) + 1;
  RAILCAR_CHECK(m >= 2, g.file, "resampling spacing is longer than the file");
  std::array<std::vector<double>, 4> out;
  for (int c = 0; c < 4; ++c) out[c].resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const RailPoint p = fine.at(s0 + h * double(k));
    out[0][k] = p.z_left;
    out[1][k] = p.z_right;
    out[2][k] = p.y_left;
    out[3][k] = p.y_right;
  }
  return SampledTrack(s0, h, std::move(out), outside);
}

std::shared_ptr<const SampledTrack> readMeasuredTrack(const MeasuredSpec& spec) {
  const GeometryData g = readGeometryFile(spec.file);
  const SampledTrack::Outside outside =
      spec.past_end == PastEnd::Smooth ? SampledTrack::Outside::Zero : SampledTrack::Outside::Clamp;
  return std::make_shared<const SampledTrack>(
      resampleGeometry(g, spec.spacing_in, spec.band_min_wavelength_in, spec.band_max_wavelength_in, outside));
}

void shareMeasuredTracks(TrackSpec& spec) {
  for (MeasuredSpec& m : spec.measured)
    if (!m.resampled) m.resampled = readMeasuredTrack(m);
}

MeasuredTrack::MeasuredTrack(const MeasuredSpec& spec, const WheelBase& wheels, double run_length_in)
    : ProfileSource(wheels), spec_(spec), track_(spec.resampled ? spec.resampled : readMeasuredTrack(spec)) {
  const SampledTrack& track = *track_;
  start_in_ = spec.start_given ? spec.start_in : track.start_in() + wheels.span_in();
  if (run_length_in > 0.0 && wheels.speed_in_per_s > 0.0) {
    const double nyquist_hz = wheels.speed_in_per_s / (2.0 * track.spacing_in());
    if (nyquist_hz < kMinNyquist_hz)
      throw InputError(spec.file, "spacing",
                       "spacing " + ft(track.spacing_in()) + " is too coarse for " +
                           yaml::formatNumber(wheels.speed_in_per_s / units::kInPerSecPerMph) + " mph: the wheels see at most V/(2h) = " +
                           yaml::formatNumber(std::round(nyquist_hz * 100) / 100) + " Hz, below " +
                           yaml::formatNumber(kMinNyquist_hz) + " Hz (docs/track.md); use a finer file or a higher speed");
  }
  if (run_length_in > 0.0) {
    const double from = start_in_ - wheels.span_in(), to = start_in_ + run_length_in;
    const double eps = 1e-9 * std::max(1.0, std::fabs(to));
    if (spec.past_end == PastEnd::Error && (from < track.start_in() - eps || to > track.end_in() + eps))
      throw InputError(spec.file, "distance",
                       "the run needs track from " + ft(from) + " (rear axle at t = 0) to " + ft(to) +
                           " (leading axle at the end), the file covers " + ft(track.start_in()) + " to " +
                           ft(track.end_in()) + " (set past_end: smooth to run on smooth track beyond it, "
                           "or start_ft / a shorter duration)");
  }
}

RailPoint MeasuredTrack::geometry(double s_in) const {
  RailPoint p = track_->at(s_in + start_in_);
  if (spec_.scale != 1.0) {
    p.z_left *= spec_.scale; p.z_right *= spec_.scale; p.y_left *= spec_.scale; p.y_right *= spec_.scale;
    p.dz_left *= spec_.scale; p.dz_right *= spec_.scale; p.dy_left *= spec_.scale; p.dy_right *= spec_.scale;
  }
  return p;
}

}  // namespace railcar
