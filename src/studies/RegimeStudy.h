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
#include "studies/SuiteFiles.h"

namespace railcar::studies {

struct StudyOptions {
  std::string engine = "simbody";
  EngineSettings engine_settings;
  std::optional<IntegratorOptions> integrator;   // empty: defaultIntegratorOptions(engine)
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
};

/// The static reference of a case (studies/CriterionQuantity.h): every channel at the static
/// equilibrium on level track of the options' engine, the vehicle and the scenario's freight, on
/// an engine built without the scenario's track (channels() applies the rail inputs of its time,
/// and a rail-joint track is not level at t = 0).
StaticReference levelTrackReference(const Scenario& scenario, const VehicleParameters& vehicle,
                                    const StudyOptions& options);

/// Called (serialized) after each case with the cases done and the total.
using StudyProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Checks what needs the vehicle (steady-state windows, the scenario of every case) before any
/// run, then runs the cases. Throws railcar::Error (InputError naming the regime file and key
/// for a regime that cannot run) and the first failing case's error in case order.
StudyResult runStudy(const Suite& suite, const VehicleParameters& vehicle, const StudyOptions& options,
                     const StudyProgress& progress = {});

/// results.json (docs/regimes.md "results.json").
nlohmann::json studyJson(const StudyResult& r, const Suite& suite);

}  // namespace railcar::studies
