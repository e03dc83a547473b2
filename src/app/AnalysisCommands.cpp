#include "app/AnalysisCommands.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/Modes.h"
#include "app/CommonOptions.h"
#include "railcar/OptionBounds.h"
#include "output/ResultFolder.h"
#include "railcar/Reports.h"
#include "analysis/Spectrum.h"
#include "analysis/Sweep.h"
#include "analysis/SweepVerification.h"
#include "core/Error.h"
#include "core/NumberText.h"
#include "engines/EngineRegistry.h"
#include "railcar/Analyses.h"
#include "model/VehicleLoader.h"
#include "output/CsvWriter.h"
#include "app/UniformSampling.h"
#include "output/FiniteJson.h"
#include "scenario/ScenarioBounds.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"

namespace railcar::app {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool parseDouble(const std::string& f, double& v) { return parseFiniteNumber(f, v); }

struct Band {
  double lo_hz, hi_hz;
};

/// "LO:HI" in Hz, 0 <= LO < HI <= Nyquist.
Band parseBand(const std::string& text, double nyquist_hz) {
  const std::size_t c = text.find(':');
  double lo = 0.0, hi = 0.0;
  if (c == std::string::npos || text.find(':', c + 1) != std::string::npos || !parseDouble(text.substr(0, c), lo) ||
      !parseDouble(text.substr(c + 1), hi))
    throw Error("--band: expected LO:HI in Hz (e.g. 0.5:20), got '" + text + "'");
  if (!(lo >= 0.0) || !(hi > lo)) throw Error("--band: need 0 <= LO < HI, got '" + text + "'");
  if (hi > nyquist_hz * (1.0 + 1e-12))
    throw Error("--band: HI (" + num(hi) + " Hz) is above the Nyquist frequency (" + num(nyquist_hz) + " Hz)");
  return {lo, hi};
}

std::string psdUnit(const std::string& unit) { return unit.empty() ? "unit^2/Hz" : unit + "^2/Hz"; }

}  // namespace

struct AnalysisCommands::State {
  CLI::App* spectrum = nullptr;
  CLI::App* sweep = nullptr;
  CLI::App* modes = nullptr;

  struct {
    std::string run;
    std::string channel;
    std::string band;
    std::optional<double> segment_s;
    std::optional<double> period_s;
    double t_start_s = 0.0;
    bool json = false;
  } sp;

  struct {
    ModelOptions model;
    std::string speeds;
    int jobs = 0;
    std::string out;
    std::optional<double> rtol;        // empty: the engine's default
    bool event_location = true;        // --event-location / --no-event-location
    bool stick_slip_location = false;  // --locate-stick-slip
    std::string direction;             // empty: independent runs
    SteadyStateChoice steady;
    bool quiet = false;
    VerifyChoice verify;               // empty engine: no verification (docs/cli.md)
  } sw;

  struct {
    ModelOptions model;
    std::optional<double> angle_length_in;
    bool json = false;
  } mo;

  int runSpectrum();
  int runSweep();
  int runModes();
};

AnalysisCommands::AnalysisCommands(CLI::App& app) : s_(std::make_unique<State>()) {
  State& s = *s_;
  // ------------------------------------------------------------ spectrum
  s.spectrum = app.add_subcommand(
      "spectrum",
      "amplitude spectrum, Welch PSD, dominant frequency and band RMS of one channel of a run; the paper's "
      "FREQ Fourier series with --period-s (docs/analysis.md)");
  s.spectrum->add_option("--run", s.sp.run, "run directory holding timeseries.csv (or the CSV file itself)")
      ->required();
  s.spectrum->add_option("--channel", s.sp.channel, "channel name, e.g. freight_lateral_accel_g")->required();
  s.spectrum->add_option("--band", s.sp.band, "RMS band LO:HI, Hz (default: the whole PSD)");
  s.spectrum->add_option("--segment-s", s.sp.segment_s,
                         "Welch segment length, s (default: 2/5 of the record: 4 half-overlapping segments)")
      ->check(checkedNumber(option_bounds::kSpectrumTime));
  s.spectrum->add_option("--period-s", s.sp.period_s,
                         "period tau, s: also the Fourier series (FREQ/DFSRIE) of [t-start, t-start + tau)")
      ->check(checkedNumber(option_bounds::kSpectrumTime));
  s.spectrum->add_option("--t-start-s", s.sp.t_start_s, "analyse the record from this time on, s")
      ->check(checkedNumber(option_bounds::kSpectrumStart))
      ->capture_default_str();
  s.spectrum->add_flag("--json", s.sp.json, "print JSON");

  // ------------------------------------------------------------ sweep
  s.sweep = app.add_subcommand(
      "sweep", "run a scenario at a list of speeds in parallel; write DIR/sweep.csv and DIR/sweep.json with the "
               "critical speed (maximum roll peak to peak; maximum center-plate load for bounce)");
  addModelOptions(s.sweep, s.sw.model, ModelOptionSet{/*speed=*/false, /*duration=*/true, /*damping=*/true});
  s.sweep->add_option("--speeds", s.sw.speeds, "speeds LO:HI:STEP, mph (e.g. 10:30:0.5; at most 1000 runs)")
      ->required();
  s.sweep->add_option("--jobs", s.sw.jobs, "parallel runs (default: the number of cores)")
      ->check(checkedNumber(option_bounds::kJobs));
  s.sweep->add_option("--rtol", s.sw.rtol,
                      "dopri5 relative tolerance (absolute = rtol/100); default: " + defaultToleranceList() +
                          " (docs/performance.md)")
      ->check(checkedNumber(option_bounds::kRtol));
  addEventLocationOptions(s.sweep, s.sw.event_location);
  addLocateStickSlipOption(s.sweep, s.sw.stick_slip_location);
  s.sweep->add_option("--direction", s.sw.direction,
                      "up | down | both: run the speeds in order, each continuing from the previous speed's final "
                      "state (rising, falling, or both branches), to show the jump and its hysteresis; default: each "
                      "speed independently from the static equilibrium (docs/analysis.md)")
      ->check(CLI::IsMember({"up", "down", "both"}));
  addSteadyStateOptions(s.sweep, s.sw.steady);
  s.sweep->add_option("--out", s.sw.out, "output directory (default: out/sweep-SCENARIO)");
  s.sweep->add_flag("--quiet", s.sw.quiet, "no progress bar");
  addVerifyOptions(s.sweep, s.sw.verify,
                   "the sweep's worst runs (largest critical metric; of both branches with --direction, each from "
                   "the state its run started from)",
                   "sweep.json \"verification\" (the headline metrics' relative differences)");

  // ------------------------------------------------------------ modes
  s.modes = app.add_subcommand(
      "modes", "linear modes about the static equilibrium on level track (viscous damping): frequency, damping "
               "ratio, dominant DOFs");
  // --speed-mph sets the speed of the C-1 equivalent viscous damping (default: the scenario's)
  addModelOptions(s.modes, s.mo.model, ModelOptionSet{/*speed=*/true, /*duration=*/false, /*damping=*/false});
  s.modes->add_option("--angle-length-in", s.mo.angle_length_in,
                      "one length for every angle in the mode shapes, in (e.g. 60, the car-body half-width; "
                      "default: each body's radius of gyration about the axis)")
      ->check(checkedNumber(option_bounds::kAngleLength));
  s.modes->add_flag("--json", s.mo.json, "print JSON");
}

AnalysisCommands::~AnalysisCommands() = default;

bool AnalysisCommands::selected() const {
  return s_->spectrum->parsed() || s_->sweep->parsed() || s_->modes->parsed();
}

int AnalysisCommands::run() {
  if (s_->spectrum->parsed()) return s_->runSpectrum();
  if (s_->sweep->parsed()) return s_->runSweep();
  if (s_->modes->parsed()) return s_->runModes();
  return 1;
}

// ------------------------------------------------------------------ spectrum
int AnalysisCommands::State::runSpectrum() {
  namespace fs = std::filesystem;
  const std::string path = fs::is_directory(sp.run) ? (fs::path(sp.run) / "timeseries.csv").string() : sp.run;
  if (!fs::exists(path)) throw Error("--run: no file '" + path + "'");
  const TimeSeries ts = readTimeSeriesCsv(path);
  if (!ts.has(sp.channel))
    throw Error("--channel: no channel '" + sp.channel + "' in " + path + " (its header line lists the channels)");
  const auto& t_all = ts.time();
  const auto& x_all = ts.column(sp.channel);
  if (t_all.size() < 16) throw Error("--run: " + path + " has " + std::to_string(t_all.size()) + " samples; at least 16 are needed");
  const double dt = uniformSampleInterval(t_all, path);
  const double fs_hz = 1.0 / dt;
  if (!(sp.t_start_s >= 0.0)) throw Error("--t-start-s: expected a time >= 0 s, got " + num(sp.t_start_s));
  std::size_t i0 = 0;
  while (i0 < t_all.size() && t_all[i0] < sp.t_start_s - 1e-9 * dt) ++i0;
  if (t_all.size() - i0 < 16)
    throw Error("--t-start-s: " + num(sp.t_start_s) + " s leaves " + std::to_string(t_all.size() - i0) +
                " samples; at least 16 are needed (the record ends at " + num(t_all.back()) + " s)");
  const std::vector<double> t(t_all.begin() + static_cast<long>(i0), t_all.end());
  const std::vector<double> x(x_all.begin() + static_cast<long>(i0), x_all.end());
  const double record_s = t.back() - t.front() + dt;

  std::size_t seg = 0;
  if (sp.segment_s) {
    if (!(*sp.segment_s > 0.0)) throw Error("--segment-s: expected a positive length, got " + num(*sp.segment_s));
    seg = static_cast<std::size_t>(std::llround(*sp.segment_s * fs_hz));
    if (seg > x.size())
      throw Error("--segment-s: " + num(*sp.segment_s) + " s is longer than the record analysed (" + num(record_s) +
                  " s from --t-start-s " + num(t.front()) + " s)");
    if (seg < 8)
      throw Error("--segment-s: " + num(*sp.segment_s) + " s holds fewer than 8 samples (sample interval " + num(dt) +
                  " s)");
  }
  std::optional<Band> band;
  if (!sp.band.empty()) band = parseBand(sp.band, 0.5 * fs_hz);

  const std::string unit = analysis::channelUnit(sp.channel);
  const auto amp = analysis::amplitudeSpectrum(x, fs_hz);
  const auto dom = analysis::dominantComponent(x, fs_hz);
  const auto psd = analysis::welchPsd(x, fs_hz, seg);
  double rms = 0.0;
  if (band) {
    try {
      rms = analysis::bandRms(psd, band->lo_hz, band->hi_hz);
    } catch (const Error&) {
      throw Error("--band: no PSD bin in " + sp.band + " Hz (resolution " + num(psd.resolution_hz) +
                  " Hz); widen the band or use a longer --segment-s");
    }
  } else {
    rms = analysis::totalRms(psd);
  }
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());

  std::optional<analysis::FourierSeries> series;
  if (sp.period_s) {
    if (!(*sp.period_s > 0.0)) throw Error("--period-s: expected a positive period, got " + num(*sp.period_s));
    if (t.front() + *sp.period_s > t.back() + dt * (1.0 + 1e-6))
      throw Error("--period-s: the period [" + num(t.front()) + ", " + num(t.front() + *sp.period_s) +
                  ") s does not fit in the record (it ends at " + num(t.back()) + " s)");
    if (*sp.period_s * fs_hz < 4.0)
      throw Error("--period-s: " + num(*sp.period_s) + " s holds fewer than 4 samples (sample interval " + num(dt) + " s)");
    series = analysis::fourierSeriesOfPeriod(t, x, t.front(), *sp.period_s);
  }

  nlohmann::json j;
  j["file"] = path;
  j["channel"] = sp.channel;
  j["unit"] = unit;
  j["t_start_s"] = t.front();
  j["record_s"] = record_s;
  j["samples"] = x.size();
  j["sample_rate_hz"] = fs_hz;
  j["mean"] = mean;
  j["dominant_frequency_hz"] = dom.frequency_hz;
  j["dominant_amplitude"] = dom.amplitude;
  j["dominant_amplitude_unit"] = unit;
  j["rms"] = rms;
  j["rms_unit"] = unit;
  j["rms_band_hz"] = band ? nlohmann::json::array({band->lo_hz, band->hi_hz})
                          : nlohmann::json::array({0.0, psd.frequency_hz.back()});
  j["psd"] = {{"frequency_hz", psd.frequency_hz},
              {"density", psd.density},
              {"unit", psdUnit(unit)},
              {"window", "hann"},
              {"overlap", 0.5},
              {"detrend", "mean of each segment"},
              {"one_sided", true},
              {"segment_s", static_cast<double>(psd.segment_samples) * dt},
              {"segment_samples", psd.segment_samples},
              {"segments", psd.segments},
              {"resolution_hz", psd.resolution_hz}};
  j["amplitude_spectrum"] = {{"frequency_hz", amp.frequency_hz},
                             {"amplitude", amp.amplitude},
                             {"unit", unit},
                             {"window", "hann, coherent gain corrected"}};
  if (series) {
    j["fourier_series"] = {{"period_s", series->period_s},
                           {"t_start_s", t.front()},
                           {"samples", series->samples},
                           {"a0_over_2", 0.5 * series->a0},
                           {"frequency_hz", series->frequency_hz},
                           {"a", series->a},
                           {"b", series->b},
                           {"amplitude", series->amplitude},
                           {"amplitude_unit", unit},
                           {"psd", series->psd},
                           {"psd_unit", psdUnit(unit) + " (the paper's FREQ: amplitude^2 / df, df = 1/tau)"}};
  }
  requireFiniteJson(j, "spectrum");   // text or JSON: no inf or NaN leaves (issue 15)
  if (sp.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "railcar spectrum: " << sp.channel << " of " << path << ", " << num(t.front()) << " to "
            << num(t.back()) << " s (" << x.size() << " samples at " << num(fs_hz) << " Hz)\n\n"
            << "  dominant frequency      " << std::setprecision(5) << dom.frequency_hz << " Hz\n"
            << "  dominant amplitude      " << dom.amplitude << " " << unit << "\n"
            << "  rms                     " << rms << " " << unit << " ("
            << (band ? "band " + sp.band + " Hz" : std::string("all frequencies")) << ")\n"
            << "  mean                    " << mean << " " << unit << "\n"
            << "  Welch PSD               Hann window, 50% overlap, " << psd.segments << " segments of "
            << num(static_cast<double>(psd.segment_samples) * dt) << " s, resolution " << num(psd.resolution_hz)
            << " Hz\n\n";
  const double fmax = band ? band->hi_hz : std::min(psd.frequency_hz.back(), 10.0);
  std::cout << std::setw(14) << "frequency Hz" << std::setw(18) << ("PSD " + psdUnit(unit)) << "\n";
  for (std::size_t k = 0; k < psd.frequency_hz.size() && psd.frequency_hz[k] <= fmax + 1e-12; ++k)
    std::cout << std::fixed << std::setprecision(4) << std::setw(14) << psd.frequency_hz[k] << std::scientific
              << std::setprecision(4) << std::setw(18) << psd.density[k] << "\n";
  std::cout << std::defaultfloat;
  if (series) {
    std::cout << "\nFourier series of one period (FREQ/DFSRIE), tau = " << series->period_s << " s, "
              << series->samples << " points; a0/2 = " << 0.5 * series->a0 << " " << unit << "\n"
              << std::setw(14) << "frequency Hz" << std::setw(16) << ("amplitude " + unit) << std::setw(18)
              << ("PSD " + psdUnit(unit)) << "\n";
    for (std::size_t k = 0; k < series->frequency_hz.size() && series->frequency_hz[k] <= fmax + 1e-12; ++k)
      std::cout << std::fixed << std::setprecision(4) << std::setw(14) << series->frequency_hz[k] << std::setw(16)
                << series->amplitude[k] << std::setw(18) << series->psd[k] << "\n";
    std::cout << std::defaultfloat;
  }
  return 0;
}

// ------------------------------------------------------------------ sweep
int AnalysisCommands::State::runSweep() {
  const std::vector<double> speeds = analysis::parseSpeeds(sw.speeds, "--speeds");
  for (double v : speeds)   // the speeds a run accepts (scenario/ScenarioBounds.h)
    if (!scenario_bounds::kSpeed.contains(v))
      throw Error("--speeds: every speed must be " + scenario_bounds::kSpeed.expected() + ", got " +
                  roundTripText(v) + " mph in '" + sw.speeds + "'");
  const Loaded model = loadModel(sw.model);
  const VehicleParameters& vehicle = model.vehicle;
  const Scenario& scenario = model.scenario;

  analysis::SweepOptions o;
  o.engine = sw.model.engine;
  o.engine_settings = engineSettings(sw.model);
  o.jobs = sw.jobs;
  o.direction = analysis::parseSweepDirection(sw.direction);
  o.steady_state = steadyStateOptions(sw.steady);
  o.integrator = defaultIntegratorOptions(sw.model.engine, vehicle.damping.model);
  o.integrator.locate_events = sw.event_location;
  o.integrator.locate_stick_slip = sw.stick_slip_location;
  if (sw.rtol) {
    o.integrator.relative_tolerance = *sw.rtol;
    o.integrator.absolute_tolerance = *sw.rtol * 1e-2;
  }
  analysis::SweepProgress progress;
  const ProgressBar bar(sw.quiet);
  if (bar.enabled())
    progress = [&bar](double fraction, std::size_t done, std::size_t total) {
      bar.draw(done == total ? 1.0 : fraction, std::to_string(done) + "/" + std::to_string(total) + " runs");
    };
  // both files in a temporary folder, moved into place together (output/ResultFolder.h)
  ResultFolder folder(sw.out.empty() ? defaultOutputFolder("sweep-", scenario.name) : sw.out, sweepFolderEntries());

  const analysis::SweepResult r = analysis::runSweep(vehicle, scenario, speeds, o, progress);
  nlohmann::json j = sweepReport(r, model.vehicle, model.scenario, o.integrator);
  std::optional<analysis::SweepVerification> verification;
  if (!sw.verify.engine.empty()) {   // the worst cases again on the reference engine, at its own tolerance
    analysis::SweepOptions ov = o;
    ov.engine = sw.verify.engine;
    ov.integrator = defaultIntegratorOptions(sw.verify.engine, vehicle.damping.model);
    if (sw.rtol) ov.integrator = o.integrator;
    ov.integrator.locate_events = sw.event_location;
    ov.integrator.locate_stick_slip = sw.stick_slip_location;
    verification = analysis::verifySweep(vehicle, scenario, r, ov, sw.verify.cases);
    j["verification"] = analysis::verificationJson(*verification);
  }
  writeTextFileAtomically(folder.file("sweep.csv"), analysis::sweepCsv(r));
  writeTextFileAtomically(folder.file("sweep.json"), j.dump(2) + "\n");
  folder.commit();
  const std::string& dir = folder.destination();
  std::cout << "railcar sweep: " << r.scenario << ", " << speeds.size() << " speeds, ";
  if (o.steady_state.enabled)
    std::cout << "each until " << o.steady_state.channel << " settles to " << o.steady_state.tolerance
              << " (at most " << o.steady_state.max_duration_s << " s)";
  else
    std::cout << r.duration_s << " s each";
  std::cout << ", engine " << r.engine << ", " << r.jobs << " jobs"
            << (sw.direction.empty() ? "" : ", direction " + sw.direction) << "\n\n"
            << analysis::formatSweepTable(r);
  if (verification) std::cout << "\n" << analysis::formatVerificationTable(*verification, r.engine) << "\n";
  std::cout << "wrote " << dir << "/sweep.csv and " << dir << "/sweep.json\n"
            << std::fixed << std::setprecision(1) << "wall time " << r.wall_time_s << " s\n";
  return 0;
}

// ------------------------------------------------------------------ modes
int AnalysisCommands::State::runModes() {
  const Loaded model = loadModel(mo.model);
  const VehicleParameters& vehicle = model.vehicle;
  const Scenario& scenario = model.scenario;
  const ModelModes m = modelModes(makeModel(vehicle, scenario, engineSettings(mo.model)), mo.model.engine,
                                  mo.angle_length_in);
  const analysis::ModesResult& r = m.modes;
  if (mo.json) {
    const nlohmann::json j = modesReport(m, model.vehicle, model.scenario);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "railcar modes: engine " << m.engine << ", linearized about the static equilibrium on level "
            << "track; viscous damping (C-1 at " << scenario.speed_mph << " mph), freight at "
            << scenario.freight.name << "\n\n"
            << analysis::formatModesTable(r);
  return 0;
}

}  // namespace railcar::app
