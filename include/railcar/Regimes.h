#pragma once
// railcar's public C++ API (docs/library.md), part 5: the service-worthiness study of `railcar
// regimes` (docs/regimes.md). A suite (studies::loadSuite: models/suites/*.yaml, schema
// railcar-suite-1) lists regimes, each a speed range over a track perturbation judged against
// criteria; the result is results.json's content (studies::studyJson).
#include <string>

#include "railcar/Run.h"
#include "studies/RegimeStudy.h"
#include "studies/SuiteFiles.h"

namespace railcar {

/// A suite file, or a name in modelsDirectory()/suites ("tangent_track"); throws
/// railcar::ArgumentError (argument "suite") otherwise.
std::string resolveSuitePath(const std::string& name_or_path);

/// Every regime x speed case of `suite` on `vehicle` (each regime names its own track, freight and
/// run control), each run on a new engine `options.engine` with `settings` and the integrator of
/// `options` (its steady-state fields are not used: the regimes say how long to run), spread over
/// `jobs` threads (<= 0: all cores); the result does not depend on `jobs`. Throws railcar::Error
/// as studies::runStudy (a regime that cannot run names its file and key).
studies::StudyResult runRegimes(const studies::Suite& suite, const VehicleParameters& vehicle,
                                const RunOptions& options, const EngineSettings& settings = {}, int jobs = 0,
                                const studies::StudyProgress& progress = {});

}  // namespace railcar
