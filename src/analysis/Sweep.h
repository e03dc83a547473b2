#pragma once
// Speed sweeps (docs/analysis.md): the same scenario at a list of speeds, each run on
// its own engine (makeEngine), spread over worker threads. Each run is
// independent and deterministic and its row is stored at its speed's index, so the
// result does not depend on the number of threads.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/VehicleParameters.h"
#include "output/TimeSeries.h"
#include "scenario/Scenario.h"
#include "sim/Simulation.h"

namespace railcar::analysis {

/// Parses "LO:HI:STEP" (mph) into the speeds LO, LO + STEP, ... <= HI (within
/// 1e-9 STEP, so 10:30:0.5 ends at 30), each rounded to 1e-9 mph. Throws
/// railcar::Error, with `option` (the caller's name of the text, e.g. the CLI's "--speeds")
/// leading the message:
///   OPTION: expected LO:HI:STEP in mph (e.g. 10:30:0.5), got 'X'
///   OPTION: 'X' is not a number
///   OPTION: LO, HI and STEP must be positive, got 'X'
///   OPTION: LO (30 mph) must not exceed HI (10 mph)
///   OPTION: 'X' gives N runs; at most 1000 are allowed
std::vector<double> parseSpeeds(const std::string& text, const std::string& option = "speeds");

constexpr std::size_t kMaxSweepRuns = 1000;

/// Headline metrics of one run (docs/analysis.md "Sweep outputs").
struct SweepRow {
  double speed_mph = 0.0;
  double max_roll_pp_deg = 0.0;             // summary max_roll_pp_deg
  double time_of_max_roll_s = 0.0;          // (0 if the roll never changes)
  double min_wheels_front_left_lb = 0.0;    // max unloading: min of the left-front two-wheel load
  double wheel_lift_total_s = 0.0;          // sum of wheel_lift_durations_s
  int wheel_lift_count = 0;                 // number of wheel-lift intervals
  double max_centerplate_lb = 0.0;          // max of the front and rear center-plate loads
  double max_wheel_load_lb = 0.0;           // max single-wheel load
  double freight_lateral_pp_g = 0.0;
  double freight_vertical_pp_g = 0.0;
  double carbody_cg_lateral_pp_g = 0.0;
  double carbody_cg_vertical_pp_g = 0.0;
  long force_evaluations = 0;
  double duration_s = 0.0;                  // simulated time of this run
  bool settled = true;                      // steady state reached (true for fixed-duration runs)
  double settle_time_s = 0.0;               // steady state: when it settled (or the maximum duration)
  double steady_amplitude = 0.0;            // steady state: settled per-cycle amplitude of the channel
};

/// How the speeds are run: each from the static equilibrium (independent, in parallel), or
/// one after the other, each continuing from the previous speed's final state, rising
/// (up), falling (down) or both (two branches in parallel), as a train accelerates or
/// coasts through a resonance (docs/analysis.md "Branches").
enum class SweepDirection { Independent, Up, Down, Both };
/// "up" | "down" | "both" (and "" for independent); throws railcar::ArgumentError (argument "direction").
SweepDirection parseSweepDirection(const std::string& text);

struct SweepOptions {
  std::string engine = "simbody";
  EngineSettings engine_settings;           // the closed-form variant
  IntegratorOptions integrator;
  int jobs = 0;                             // worker threads; <= 0: std::thread::hardware_concurrency()
  std::optional<double> duration_s;         // override of the scenario's duration
  SweepDirection direction = SweepDirection::Independent;
  SteadyStateOptions steady_state;          // enabled: each run until its response settles
};

struct SweepResult {
  std::string scenario;
  std::string engine;
  double duration_s = 0.0;
  int jobs = 0;                             // threads actually used
  std::vector<SweepRow> rows;               // in the order of the speeds (up branch for --direction both)
  SweepDirection direction = SweepDirection::Independent;
  std::vector<SweepRow> up, down;           // the branches (ascending speed order), when run
  /// The state each branch run started from (the previous speed's final state; empty for the
  /// branch's first run, from the static equilibrium), by speed index like `up` and `down`.
  std::vector<Eigen::VectorXd> up_start, down_start;
  double critical_speed_up_mph = 0.0, critical_speed_down_mph = 0.0;
  bool steady_state = false;
  std::string settle_channel;
  double critical_speed_mph = 0.0;          // speed of the maximum of critical_metric (first if tied)
  std::string critical_metric;              // max_roll_pp_deg (rocking) or max_centerplate_lb (bounce)
  double wall_time_s = 0.0;
};

/// Called (from worker threads, serialized) with the fraction of all the work done
/// (0..1) and the number of finished runs.
using SweepProgress = std::function<void(double fraction, std::size_t runs_done, std::size_t runs_total)>;

/// Runs `scenario` at every speed. Throws railcar::Error naming the speed if a run
/// fails (the first failure in speed order).
SweepResult runSweep(const VehicleParameters& vehicle, const Scenario& scenario, const std::vector<double>& speeds_mph,
                     const SweepOptions& options, const SweepProgress& progress = {});

/// One run of a sweep: `scenario` (already at its speed, as runSweep sets it) at `speed_mph` on a
/// new engine `options.engine`, from `start` (a branch's previous final state; empty: the static
/// equilibrium), ending on whole excitation cycles when `continuing`; its row, and its final state
/// in `final_state` if given. Throws railcar::Error as simulate().
SweepRow runSweepCase(const VehicleParameters& vehicle, const Scenario& scenario, double speed_mph,
                      const SweepOptions& options, const std::optional<Eigen::VectorXd>& start, bool continuing,
                      Eigen::VectorXd* final_state = nullptr, const ProgressCallback& progress = {});

/// The metrics of one run: its summary (computeSummary's keys) and, for the minimum
/// of wheels_front_left_lb, its time series.
SweepRow sweepRow(double speed_mph, const TimeSeries& series, const nlohmann::json& summary);

/// The row of a finished run at `speed_mph`: sweepRow() of its dense samples and summary, with its
/// force evaluations, duration and steady-state result (what a sweep stores for that speed).
SweepRow sweepRowOf(double speed_mph, const RunResult& r);
/// The same with the run's summary (summarizeRun(r)) already computed.
SweepRow sweepRowOf(double speed_mph, const RunResult& r, const nlohmann::json& summary);

/// sweep.json: {"critical_speed_mph", "scenario", "engine", "duration_s", "jobs",
/// "rows": [{"speed_mph", "max_roll_pp_deg", ..., "settled"}], and with a direction
/// "branches": {"up": rows, "down": rows} (each in ascending speed order) and
/// "critical_speed_up_mph" / "critical_speed_down_mph"}.
nlohmann::json sweepJson(const SweepResult& r);
/// sweep.csv: header of the row keys (units in the names), one line per speed;
/// numbers round-trip exactly.
std::string sweepCsv(const SweepResult& r);
/// The table printed on the terminal.
std::string formatSweepTable(const SweepResult& r);

}  // namespace railcar::analysis
