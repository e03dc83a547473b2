#pragma once
// Frequency-domain analysis of a uniformly sampled signal (docs/analysis.md):
//
//   * amplitudeSpectrum: single-sided Fourier amplitude spectrum, Hann window with
//     coherent-gain correction, so a sinusoid A sin(2 pi f t) whose frequency falls on
//     a bin reads A at f (off-bin: up to 15% low, the Hann scalloping loss);
//   * dominantComponent: the largest component, its frequency and amplitude refined
//     between the bins (maximum of the Hann-windowed DTFT), so any sinusoid reads
//     its amplitude;
//   * welchPsd: Welch's power spectral density, Hann window, 50% overlap, each
//     segment detrended by its mean, one-sided, in signal^2/Hz, so that
//     integral PSD df = variance (Parseval);
//   * bandRms: sqrt(integral of the PSD over [lo, hi]);
//   * fourierSeries: the paper's program FREQ with subroutine DFSRIE (App. B):
//     the Fourier coefficients a_k, b_k of one period tau, the harmonic
//     amplitudes sqrt(a_k^2 + b_k^2) at k / tau Hz and the paper's "PSD"
//     amplitude^2 / df with df = 1 / tau.
//
// Every transform is FFTW's (fftw3, real-to-complex). Every function throws
// railcar::Error for a bad argument (too few samples, non-positive rate, ...).
#include <cstddef>
#include <string>
#include <vector>

namespace railcar::analysis {

struct AmplitudeSpectrum {
  std::vector<double> frequency_hz;   // k fs / N, k = 0 .. N/2
  std::vector<double> amplitude;      // signal units; [0] is the mean (0 after detrending)
};

/// Hann-windowed single-sided amplitude spectrum of x sampled at fs (Hz), after
/// removing the mean. amplitude_k = 2 |X_k| / sum(w) (k > 0; at k = N/2 of an even N
/// the factor is 1), X_k the DFT of w x. Needs at least 4 samples.
AmplitudeSpectrum amplitudeSpectrum(const std::vector<double>& x, double fs_hz);

struct Component {
  double frequency_hz = 0.0;
  double amplitude = 0.0;   // amplitude of the sinusoid (signal units)
};

/// The dominant (largest) non-DC component of x: the peak bin of
/// amplitudeSpectrum(), refined by maximizing the Hann-windowed DTFT magnitude
/// within +-1 bin of it (golden-section search), amplitude = 2 |X(f)| / sum(w).
/// For a single sinusoid the result is exact up to the window's leakage from
/// the negative frequency (< 1e-3 relative for 10 or more periods in the record).
Component dominantComponent(const std::vector<double>& x, double fs_hz);

struct Psd {
  std::vector<double> frequency_hz;   // k / (L dt), k = 0 .. L/2
  std::vector<double> density;        // signal^2 / Hz, one-sided
  double resolution_hz = 0.0;         // df = fs / L
  std::size_t segment_samples = 0;    // L
  std::size_t segments = 0;           // number of averaged segments
};

/// Welch's PSD: segments of `segment_samples` samples starting every
/// segment_samples / 2 samples (50% overlap; a remainder shorter than a segment at
/// the end is not used), each detrended by its own mean and Hann-windowed,
/// P_k = c |X_k|^2 / (fs sum(w^2)), c = 2 except at DC and (even L) Nyquist, averaged
/// over the segments. segment_samples = 0 chooses the default: 4 half-overlapping
/// segments, L = floor(2 N / 5) (docs/analysis.md). Needs 8 <= L <= N.
Psd welchPsd(const std::vector<double>& x, double fs_hz, std::size_t segment_samples = 0);

/// The default Welch segment length for N samples: floor(2 N / 5) (4 segments with
/// 50% overlap cover the record), at least 8 (if N >= 8).
std::size_t defaultSegmentSamples(std::size_t n);

/// sqrt(sum of density_k df) over the bins with lo <= f_k <= hi (Hz). Throws if
/// lo < 0, lo >= hi, or no bin falls in the band.
double bandRms(const Psd& psd, double lo_hz, double hi_hz);

/// sqrt(sum density df) over all bins: the standard deviation of the signal.
double totalRms(const Psd& psd);

struct FourierSeries {
  double period_s = 0.0;              // tau
  std::size_t samples = 0;            // NP, points of the period (y_0 .. y_{NP-1})
  double a0 = 0.0;                    // x(t) = a0/2 + sum a_k cos + b_k sin
  std::vector<double> frequency_hz;   // k / tau, k = 1 .. NH
  std::vector<double> a, b;           // a_k, b_k, k = 1 .. NH
  std::vector<double> amplitude;      // sqrt(a_k^2 + b_k^2)
  std::vector<double> psd;            // the paper's amplitude^2 / df (signal^2/Hz), df = 1/tau
};

/// DFSRIE for NP samples y_j = x(t0 + j tau / NP), j = 0 .. NP-1, of one period
/// tau: a_k = (2/NP) sum y_j cos(2 pi k j / NP), b_k = (2/NP) sum y_j sin(2 pi k j / NP),
/// k = 0 .. min(max_harmonics, NP/2) (the listing's NNH = MIN0(NH, NP/2)).
/// max_harmonics = 0: NP/2.
FourierSeries fourierSeries(const std::vector<double>& y, double period_s, std::size_t max_harmonics = 0);

/// FREQ on a sampled record (t strictly increasing): the period [t0, t0 + tau) is
/// resampled by linear interpolation onto NP = round(tau / dt) points (the samples
/// themselves when tau is a multiple of dt), then fourierSeries(). Throws if the
/// period does not fit in the record or holds fewer than 4 samples.
FourierSeries fourierSeriesOfPeriod(const std::vector<double>& t, const std::vector<double>& x, double t0_s,
                                    double period_s, std::size_t max_harmonics = 0);

/// Unit of a channel from its name suffix: *_accel_g -> "g", *_in -> "in",
/// *_deg -> "deg", *_lb -> "lb", *_in_lb -> "in lb", *_closed / *_solid -> "1",
/// time_s -> "s"; otherwise "" (unknown).
std::string channelUnit(const std::string& channel);

}  // namespace railcar::analysis
