#include "analysis/Sweep.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/Error.h"
#include "core/NumberText.h"
#include "engines/EngineRegistry.h"
#include "output/SummaryKeys.h"
#include "output/Summary.h"
#include "scenario/ScenarioLoader.h"
#include "track/MeasuredTrack.h"

namespace railcar::analysis {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Shortest round-trip text of a double.
std::string exact(double v) { return roundTripText(v); }

double parseNumber(const std::string& field, const std::string& option) {
  double v = 0.0;
  if (!parseFiniteNumber(field, v)) throw Error(option + ": '" + field + "' is not a number");
  return v;
}

}  // namespace

std::vector<double> parseSpeeds(const std::string& text, const std::string& option) {
  std::vector<std::string> f;
  std::size_t start = 0;
  for (;;) {
    const std::size_t c = text.find(':', start);
    f.push_back(text.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  if (f.size() != 3)
    throw Error(option + ": expected LO:HI:STEP in mph (e.g. 10:30:0.5), got '" + text + "'");
  const double lo = parseNumber(f[0], option), hi = parseNumber(f[1], option), step = parseNumber(f[2], option);
  if (!(lo > 0.0) || !(hi > 0.0) || !(step > 0.0))
    throw Error(option + ": LO, HI and STEP must be positive, got '" + text + "'");
  if (lo > hi) throw Error(option + ": LO (" + num(lo) + " mph) must not exceed HI (" + num(hi) + " mph)");
  const double count = std::floor((hi - lo) / step + 1e-9) + 1.0;
  if (count > static_cast<double>(kMaxSweepRuns))
    throw Error(option + ": '" + text + "' gives " + num(count) + " runs; at most " + std::to_string(kMaxSweepRuns) +
                " are allowed");
  std::vector<double> speeds;
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i)
    speeds.push_back(std::round((lo + static_cast<double>(i) * step) * 1e9) / 1e9);
  return speeds;
}

SweepDirection parseSweepDirection(const std::string& text) {
  if (text.empty()) return SweepDirection::Independent;
  if (text == "up") return SweepDirection::Up;
  if (text == "down") return SweepDirection::Down;
  if (text == "both") return SweepDirection::Both;
  throw ArgumentError("direction", "expected up, down or both, got '" + text + "'");
}

SweepRow sweepRow(double speed_mph, const TimeSeries& series, const nlohmann::json& s) {
  auto get = [&](SummaryKey key) { return summaryNumber(s, key); };   // typed: a misspelt key does not compile
  SweepRow r;
  r.speed_mph = speed_mph;
  r.max_roll_pp_deg = get(SummaryKey::MaxRollPpDeg);
  r.time_of_max_roll_s = get(SummaryKey::TimeOfMaxRollS);
  const auto& wfl = series.column("wheels_front_left_lb");
  r.min_wheels_front_left_lb = *std::min_element(wfl.begin(), wfl.end());
  const nlohmann::json& lifts = summaryValue(s, SummaryKey::WheelLiftDurationsS);
  for (const auto& d : lifts) r.wheel_lift_total_s += d.get<double>();
  r.wheel_lift_count = static_cast<int>(lifts.size());
  r.max_centerplate_lb = std::max(get(SummaryKey::MaxCenterplateFrontLb), get(SummaryKey::MaxCenterplateRearLb));
  r.max_wheel_load_lb = get(SummaryKey::MaxWheelLoadLb);
  r.freight_lateral_pp_g = get(SummaryKey::FreightLateralPpG);
  r.freight_vertical_pp_g = get(SummaryKey::FreightVerticalPpG);
  r.carbody_cg_lateral_pp_g = get(SummaryKey::CarbodyCgLateralPpG);
  r.carbody_cg_vertical_pp_g = get(SummaryKey::CarbodyCgVerticalPpG);
  return r;
}

SweepRow sweepRowOf(double speed_mph, const RunResult& r) { return sweepRowOf(speed_mph, r, summarizeRun(r)); }

SweepRow sweepRowOf(double speed_mph, const RunResult& r, const nlohmann::json& summary) {
  SweepRow row = sweepRow(speed_mph, r.dense, summary);
  row.force_evaluations = r.evaluations;
  row.duration_s = r.series.time().back();
  if (r.steady_state.requested) {
    row.settled = r.steady_state.settled;
    row.settle_time_s = r.steady_state.settle_time_s;
    row.steady_amplitude = r.steady_state.amplitude;
  }
  return row;
}

SweepRow runSweepCase(const VehicleParameters& vehicle, const Scenario& scenario, double speed_mph,
                      const SweepOptions& options, const std::optional<Eigen::VectorXd>& start, bool continuing,
                      Eigen::VectorXd* final_state, const ProgressCallback& progress) {
  auto engine = makeEngine(options.engine, vehicle, scenario, options.engine_settings);
  RunControl control = runControlFor(scenario, vehicle);
  control.steady_state = options.steady_state;
  control.end_on_whole_cycles = continuing;
  control.initial_state = start;
  const RunResult r = simulate(*engine, scenario, options.integrator, progress, control);
  if (final_state) *final_state = r.final_state;
  return sweepRowOf(speed_mph, r);
}

SweepResult runSweep(const VehicleParameters& vehicle, const Scenario& scenario, const std::vector<double>& speeds,
                     const SweepOptions& options, const SweepProgress& progress) {
  if (speeds.empty()) throw Error("sweep: no speeds");
  const auto wall_start = std::chrono::steady_clock::now();
  // A measured track's file is read and resampled once, here; every speed's scenario (a copy)
  // shares the immutable result (a 100-mile file takes about a second to parse).
  Scenario shared = scenario;
  shareMeasuredTracks(shared.track);
  // One scenario per speed, validated here (in this thread) with the loaders' own checks.
  std::vector<Scenario> scenarios;
  for (double v : speeds) {
    Scenario sc = shared;
    applyScenarioOverrides(sc, v, options.duration_s, "", vehicle);
    scenarios.push_back(sc);
  }
  // Fail early, in this thread, for an unknown engine name; the engine's own name (e.g.
  // closedform-corrected) labels the result.
  const std::string engine_name = makeEngine(options.engine, vehicle, scenarios.front(), options.engine_settings)->name();

  int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::max(1, std::min<int>(jobs, static_cast<int>(speeds.size())));

  const std::size_t n = speeds.size();
  std::vector<SweepRow> rows(n);
  std::vector<std::string> errors(n);
  std::vector<double> fraction(n, 0.0);
  std::size_t done = 0;
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  const std::size_t total_runs = options.direction == SweepDirection::Both ? 2 * n : n;
  auto report = [&]() {   // with `mutex` held
    if (!progress) return;
    double sum = 0.0;
    for (double f : fraction) sum += f;
    const double f = options.direction == SweepDirection::Independent ? sum / static_cast<double>(n)
                                                                      : static_cast<double>(done) / total_runs;
    progress(std::min(1.0, f), done, total_runs);
  };

  // One run: its row, and its final state for the next speed of a branch.
  auto runOne = [&](std::size_t i, const std::optional<Eigen::VectorXd>& start, bool continuing,
                    Eigen::VectorXd* final_state) {
    auto last = std::chrono::steady_clock::now();
    ProgressCallback cb;
    if (progress)
      cb = [&, i](double f, double) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::milliseconds(200)) return;
        last = now;
        std::lock_guard<std::mutex> lock(mutex);
        fraction[i] = std::max(fraction[i], f);
        report();
      };
    return runSweepCase(vehicle, scenarios[i], speeds[i], options, start, continuing, final_state, cb);
  };

  auto worker = [&]() {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n || failed.load()) return;
      try {
        SweepRow row = runOne(i, std::nullopt, false, nullptr);
        std::lock_guard<std::mutex> lock(mutex);
        rows[i] = row;
        fraction[i] = 1.0;
        ++done;
        report();
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        errors[i] = e.what();
        failed.store(true);
      }
    }
  };
  // A branch: the speeds one after the other, each from the previous one's final state.
  std::vector<SweepRow> up(n), down(n);
  std::vector<Eigen::VectorXd> up_start(n), down_start(n);
  auto branch = [&](bool rising, std::vector<SweepRow>& out, std::vector<Eigen::VectorXd>& starts) {
    std::optional<Eigen::VectorXd> state;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = rising ? k : n - 1 - k;
      if (failed.load()) return;
      try {
        Eigen::VectorXd final_state;
        if (state) starts[i] = *state;
        out[i] = runOne(i, state, true, &final_state);
        state = final_state;
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        report();
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        errors[i] = std::string(rising ? "(up branch) " : "(down branch) ") + e.what();
        failed.store(true);
      }
    }
  };
  std::vector<std::thread> threads;
  const SweepDirection dir = options.direction;
  if (dir == SweepDirection::Independent) {
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  } else {
    fraction.assign(n, 0.0);
    if (dir == SweepDirection::Up || dir == SweepDirection::Both) threads.emplace_back(branch, true, std::ref(up), std::ref(up_start));
    if (dir == SweepDirection::Down || dir == SweepDirection::Both) threads.emplace_back(branch, false, std::ref(down), std::ref(down_start));
    jobs = static_cast<int>(threads.size());
  }
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < n; ++i)
    if (!errors[i].empty()) throw Error("sweep: the run at " + num(speeds[i]) + " mph failed: " + errors[i]);

  SweepResult res;
  res.scenario = scenario.name;
  res.engine = engine_name;
  res.duration_s = scenarios.front().duration_s;
  res.jobs = jobs;
  res.direction = dir;
  res.steady_state = options.steady_state.enabled;
  res.settle_channel = options.steady_state.channel;
  if (dir == SweepDirection::Up || dir == SweepDirection::Both) {
    res.up = up;
    res.up_start = std::move(up_start);
  }
  if (dir == SweepDirection::Down || dir == SweepDirection::Both) {
    res.down = down;
    res.down_start = std::move(down_start);
  }
  res.rows = dir == SweepDirection::Independent ? std::move(rows) : (res.up.empty() ? res.down : res.up);
  // the critical speed: of the largest roll (rocking, half-staggered joints), or, when the
  // joints are in phase or the vertical input is otherwise the same on both rails and the car does not
  // roll (bounce; TrackSpec::symmetricVertical), of the largest center-plate load
  const bool bounce = scenario.track.symmetricVertical();
  // in steady-state mode, the settled amplitude: independent of the run's length
  const bool steady = options.steady_state.enabled;
  res.critical_metric = steady ? "steady_amplitude" : bounce ? "max_centerplate_lb" : "max_roll_pp_deg";
  auto metric = [&](const SweepRow& r) {
    return steady ? r.steady_amplitude : bounce ? r.max_centerplate_lb : r.max_roll_pp_deg;
  };
  auto critical = [&](const std::vector<SweepRow>& rs) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < rs.size(); ++i)
      if (metric(rs[i]) > metric(rs[best])) best = i;
    return rs[best].speed_mph;
  };
  res.critical_speed_mph = critical(res.rows);
  if (!res.up.empty()) res.critical_speed_up_mph = critical(res.up);
  if (!res.down.empty()) res.critical_speed_down_mph = critical(res.down);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return res;
}

namespace {

struct Column {
  const char* key;
  const char* unit;
  double (*get)(const SweepRow&);
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"speed_mph", "mph", [](const SweepRow& r) { return r.speed_mph; }},
      {"max_roll_pp_deg", "deg", [](const SweepRow& r) { return r.max_roll_pp_deg; }},
      {"time_of_max_roll_s", "s", [](const SweepRow& r) { return r.time_of_max_roll_s; }},
      {"min_wheels_front_left_lb", "lb", [](const SweepRow& r) { return r.min_wheels_front_left_lb; }},
      {"wheel_lift_total_s", "s", [](const SweepRow& r) { return r.wheel_lift_total_s; }},
      {"wheel_lift_count", "count", [](const SweepRow& r) { return static_cast<double>(r.wheel_lift_count); }},
      {"max_centerplate_lb", "lb", [](const SweepRow& r) { return r.max_centerplate_lb; }},
      {"max_wheel_load_lb", "lb", [](const SweepRow& r) { return r.max_wheel_load_lb; }},
      {"freight_lateral_pp_g", "g", [](const SweepRow& r) { return r.freight_lateral_pp_g; }},
      {"freight_vertical_pp_g", "g", [](const SweepRow& r) { return r.freight_vertical_pp_g; }},
      {"carbody_cg_lateral_pp_g", "g", [](const SweepRow& r) { return r.carbody_cg_lateral_pp_g; }},
      {"carbody_cg_vertical_pp_g", "g", [](const SweepRow& r) { return r.carbody_cg_vertical_pp_g; }},
      {"force_evaluations", "count", [](const SweepRow& r) { return static_cast<double>(r.force_evaluations); }},
      {"duration_s", "s", [](const SweepRow& r) { return r.duration_s; }},
      {"settle_time_s", "s", [](const SweepRow& r) { return r.settle_time_s; }},
      {"steady_amplitude", "", [](const SweepRow& r) { return r.steady_amplitude; }},
  };
  return c;
}

}  // namespace

nlohmann::json sweepJson(const SweepResult& r) {
  nlohmann::json j;
  j["critical_speed_mph"] = r.critical_speed_mph;
  j["critical_metric"] = r.critical_metric;
  j["scenario"] = r.scenario;
  j["engine"] = r.engine;
  j["duration_s"] = r.duration_s;
  j["jobs"] = r.jobs;
  j["wall_time_s"] = r.wall_time_s;
  auto rowsJson = [](const std::vector<SweepRow>& rows) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& row : rows) {
      nlohmann::json o;
      for (const auto& c : columns()) {
        if (std::string(c.unit) == "count")
          o[c.key] = static_cast<long>(c.get(row));
        else
          o[c.key] = c.get(row);
      }
      o["settled"] = row.settled;
      a.push_back(o);
    }
    return a;
  };
  j["rows"] = rowsJson(r.rows);
  j["steady_state"] = r.steady_state;
  if (r.steady_state) j["settle_channel"] = r.settle_channel;
  if (r.direction != SweepDirection::Independent) {
    j["direction"] = r.direction == SweepDirection::Up ? "up" : r.direction == SweepDirection::Down ? "down" : "both";
    j["branches"] = nlohmann::json::object();
    if (!r.up.empty()) {
      j["branches"]["up"] = rowsJson(r.up);
      j["critical_speed_up_mph"] = r.critical_speed_up_mph;
    }
    if (!r.down.empty()) {
      j["branches"]["down"] = rowsJson(r.down);
      j["critical_speed_down_mph"] = r.critical_speed_down_mph;
    }
  }
  return j;
}

std::string sweepCsv(const SweepResult& r) {
  std::ostringstream s;
  for (std::size_t i = 0; i < columns().size(); ++i) s << (i ? "," : "") << columns()[i].key;
  s << "\n";
  for (const auto& row : r.rows) {
    for (std::size_t i = 0; i < columns().size(); ++i) s << (i ? "," : "") << exact(columns()[i].get(row));
    s << "\n";
  }
  return s.str();
}

std::string formatSweepTable(const SweepResult& r) {
  std::ostringstream s;
  s << std::setw(7) << "speed" << std::setw(10) << "roll p-p" << std::setw(12) << "min wheels" << std::setw(10)
    << "lift" << std::setw(12) << "max CP" << std::setw(10) << "frt lat" << std::setw(10) << "frt vert" << "\n";
  s << std::setw(7) << "mph" << std::setw(10) << "deg" << std::setw(12) << "LF lb" << std::setw(10) << "total s"
    << std::setw(12) << "lb" << std::setw(10) << "p-p g" << std::setw(10) << "p-p g" << "\n";
  s << std::fixed;
  for (const auto& row : r.rows) {
    s << std::setprecision(2) << std::setw(7) << row.speed_mph << std::setw(10) << row.max_roll_pp_deg
      << std::setprecision(0) << std::setw(12) << row.min_wheels_front_left_lb << std::setprecision(3)
      << std::setw(10) << row.wheel_lift_total_s << std::setprecision(0) << std::setw(12) << row.max_centerplate_lb
      << std::setprecision(3) << std::setw(10) << row.freight_lateral_pp_g << std::setw(10)
      << row.freight_vertical_pp_g << (row.speed_mph == r.critical_speed_mph ? "  <- critical" : "") << "\n";
  }
  s << std::defaultfloat << "critical speed (maximum of " << r.critical_metric << "): " << r.critical_speed_mph << " mph\n";
  return s.str();
}

}  // namespace railcar::analysis
