#pragma once
// The data of a service-worthiness study (docs/regimes.md "Files"): criteria files (schema
// railcar-criteria-1, models/criteria/*.yaml), regime files (railcar-regime-1,
// models/regimes/*.yaml) and suite files (railcar-suite-1, models/suites/*.yaml). Strict
// loaders like every railcar input: unknown and missing keys, unknown quantities and
// evaluations, an empty speed range, a criterion the criteria file does not define, a
// window longer than the shortest run: railcar::InputError "FILE: KEY: expected ..., got ...".
#include <optional>
#include <string>
#include <vector>

#include "scenario/Scenario.h"
#include "studies/Criterion.h"

namespace railcar::studies {

struct CriteriaSet {
  std::string name;
  std::string notice;                       // "verify against the current standard before certification use"
  std::string source_file;
  std::vector<Criterion> criteria;          // in file order
  const Criterion* find(const std::string& id) const;
};

/// The speeds of a regime, mph: min, min + step, ... <= max (analysis::parseSpeeds rules).
struct SpeedRange {
  double min_mph = 0.0, max_mph = 0.0, step_mph = 0.0;
  std::vector<double> speeds() const;
};

/// How long each run lasts: until the response is periodic (steady_state: rail-joint
/// tracks only), a fixed time, or the time to travel a distance plus a settling time.
enum class RunMode { SteadyState, Duration, Distance };
struct RegimeRun {
  RunMode mode = RunMode::Duration;
  double duration_s = 0.0;                  // duration
  double distance_ft = 0.0, settle_s = 0.0; // distance: duration = distance / speed + settle
  std::string channel;                      // steady_state: the channel whose per-cycle amplitude settles
  double tolerance = 0.0;                   // steady_state (RunControl::steady_state)
  int cycles = 0;
  double max_duration_s = 0.0;
};

struct Regime {
  std::string name;
  std::string description;
  std::string source_file;
  TrackSpec track;
  std::string track_yaml;                   // the `track:` value as written (for the round trip)
  SpeedRange speeds;
  RegimeRun run;
  double output_interval_s = 0.0;           // of the stored time histories (the criteria use the dense samples)
  std::string freight_location;             // cg | roof | front_floor
  InitialEquilibrium initial_equilibrium = InitialEquilibrium::TrackAtStart;
  std::vector<std::string> criteria;        // ids of the suite's criteria file
  /// The run's duration at `speed_mph` (duration, distance), or the longest (steady state).
  double durationAt(double speed_mph) const;
  /// The shortest run of the regime over its speeds (steady state: `cycles` + 1 periods of
  /// `wavelength_in` at the top speed).
  double shortestRun_s(double wavelength_in) const;
};

struct NotModeled {
  std::string regime;
  std::string reason;
};

struct Suite {
  std::string name;
  std::string description;
  std::string source_file;
  CriteriaSet criteria;
  std::vector<Regime> regimes;
  std::vector<NotModeled> not_modeled;
};

CriteriaSet loadCriteria(const std::string& path);
/// Loads a regime; with `criteria`, every id it lists must be defined there and no window may
/// exceed the regime's shortest fixed-length run.
Regime loadRegime(const std::string& path, const CriteriaSet* criteria = nullptr);
/// Throws InputError(regime file, "criteria", ...) when a criterion of the regime has a window
/// longer than `shortest_run_s` (Regime::shortestRun_s).
void checkWindows(const Regime& r, const CriteriaSet& criteria, double shortest_run_s);
/// Loads a suite and the criteria and regime files it names (bare names: models/criteria/NAME.yaml,
/// models/regimes/NAME.yaml; paths: relative to the suite's folder).
Suite loadSuite(const std::string& path);

/// A regime file's text that loads back into the same regime (the round trip of the tests).
std::string regimeYaml(const Regime& r);

}  // namespace railcar::studies
