#pragma once
// The service-worthiness study (docs/regimes.md): every regime of a suite at every speed of
// its range, each case on its own engine, spread over worker threads; each case judged
// against its regime's criteria on the run's dense samples. Every case is deterministic and
// stored at its own index, and the worst case of a regime is chosen by a total order
// (normalized margin, then speed), so the result does not depend on the number of threads.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/VehicleParameters.h"
#include "output/TimeSeries.h"
#include "sim/EngineSettings.h"
#include "sim/Simulation.h"
#include "studies/RegimeVerification.h"
#include "studies/SuiteFiles.h"

namespace railcar::studies {

struct StudyOptions {
  std::string engine = "simbody";
  EngineSettings engine_settings;
  std::optional<IntegratorOptions> integrator;   // empty: defaultIntegratorOptions(engine, vehicle.damping.model)
  int jobs = 0;                                   // <= 0: all cores
};

struct CaseResult {
  double speed_mph = 0.0;
  std::vector<CriterionResult> criteria;          // in the regime's order
  bool pass = true;                               // every judged criterion passes
  std::string governing;                          // judged criterion with the smallest normalized margin ("" if none)
  double normalized_margin = 0.0;                 // its normalized margin
  double duration_s = 0.0;                        // simulated time
  bool settled = true;                            // steady state reached (true for fixed-length runs)
  long evaluations = 0;
};

struct RegimeResult {
  std::string name, description, source_file;
  std::vector<CaseResult> cases;                  // in speed order
  bool pass = true;
  bool judged = false;                            // has at least one judged criterion
  std::size_t worst_case = 0;                     // index into cases
  TimeSeries worst_history;                       // the worst case's output-grid channels
};

struct StudyResult {
  std::string suite, suite_file, criteria_file, criteria_notice;
  std::string vehicle, engine, damping, truck_type;
  std::vector<RegimeResult> regimes;
  std::vector<NotModeled> not_modeled;
  bool pass = true;                               // every modeled, judged criterion passes
  std::size_t cases = 0;
  int jobs = 0;
  double wall_time_s = 0.0;
  /// The governing cases rerun on a reference engine (verifyStudy; results.json "verification").
  std::optional<RegimeVerification> verification;
};

/// The static reference of a case (studies/CriterionQuantity.h): every channel at the static
/// equilibrium on level track of the options' engine, the vehicle and the scenario's freight, on
/// an engine built without the scenario's track (channels() applies the rail inputs of its time,
/// and a rail-joint track is not level at t = 0).
StaticReference levelTrackReference(const Scenario& scenario, const VehicleParameters& vehicle,
                                    const StudyOptions& options);

/// Called (serialized) after each case with the cases done and the total.
using StudyProgress = std::function<void(std::size_t done, std::size_t total)>;

/// One regime x speed case of a study: what it needs to run besides the suite, the vehicle and
/// the study options.
struct StudyCase {
  std::size_t regime = 0;                         // index into Suite::regimes
  std::size_t index = 0;                          // speed index within the regime
  Scenario scenario;
  RunControl control;
};

/// A study planned but not run: the result's header and regimes (every case at its speed, not
/// yet run) and the cases, regime by regime in speed order (the order of results.json).
struct StudyPlan {
  StudyResult result;
  std::vector<StudyCase> cases;
};

/// A case run and judged: what travels from the process that ran it to the one that assembles
/// the study (caseOutcomeJson). `history` (the run's output-grid channels) is kept only when
/// asked for; assembleStudy stores the worst case's as RegimeResult::worst_history.
struct CaseOutcome {
  CaseResult result;
  TimeSeries history;
};

/// Plans every case and checks what needs the vehicle (steady-state windows, the scenario of
/// every case, the engine name) before any run. Throws InputError naming the regime file and
/// key for a regime that cannot run, railcar::Error for an unknown engine.
StudyPlan planStudy(const Suite& suite, const VehicleParameters& vehicle, const StudyOptions& options);

/// Runs and judges plan.cases[i] on its own engine (thread-safe; deterministic). Throws
/// railcar::Error naming the regime file and speed.
CaseOutcome runStudyCase(const StudyPlan& plan, std::size_t i, const Suite& suite, const VehicleParameters& vehicle,
                         const StudyOptions& options, bool keep_history = true);

/// The study of the plan's cases' outcomes (outcomes[i] of plan.cases[i]): each regime's verdict
/// and worst case (normalized margin, then speed: independent of where and in which order the
/// cases ran). `jobs` and `wall_time_s` label the result. Throws railcar::Error if the outcomes
/// do not fit the plan.
StudyResult assembleStudy(StudyPlan plan, std::vector<CaseOutcome> outcomes, int jobs, double wall_time_s);

/// A case outcome as JSON text and back (every double round-trips exactly); the history goes
/// with it only if kept. caseOutcomeFromJson throws railcar::Error on a text that is not one.
std::string caseOutcomeJson(const CaseOutcome& outcome);
CaseOutcome caseOutcomeFromJson(const std::string& text);

/// planStudy, runStudyCase of every case over options.jobs threads, assembleStudy. Throws as
/// planStudy and the first failing case's error in case order.
StudyResult runStudy(const Suite& suite, const VehicleParameters& vehicle, const StudyOptions& options,
                     const StudyProgress& progress = {});

/// results.json (docs/regimes.md "results.json").
nlohmann::json studyJson(const StudyResult& r, const Suite& suite);

}  // namespace railcar::studies
