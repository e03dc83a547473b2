#pragma once
// railcar's public C++ API (docs/library.md), part 5: the service-worthiness study of `railcar
// regimes` (docs/regimes.md). A suite (studies::loadSuite: models/suites/*.yaml, schema
// railcar-suite-1) lists regimes, each a speed range over a track perturbation judged against
// criteria; the result is results.json's content (studies::studyJson).
#include <functional>
#include <string>
#include <vector>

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

/// The same study in three steps, for running its cases anywhere (a Dask worker: railcar.study
/// in Python, docs/distributed.md): plan the cases (regime by regime in speed order), run any
/// case by its index where the same suite and vehicle are loaded, assemble the outcomes in case
/// order. assembleRegimes(planRegimes(...), [runRegimeCase(plan, i, ...) for every i], ...) equals
/// runRegimes(...) (but for `jobs` and wall time). A case outcome travels as text:
/// studies::caseOutcomeJson / studies::caseOutcomeFromJson. Throws as runRegimes.
studies::StudyPlan planRegimes(const studies::Suite& suite, const VehicleParameters& vehicle, const RunOptions& options,
                               const EngineSettings& settings = {});
studies::CaseOutcome runRegimeCase(const studies::StudyPlan& plan, std::size_t i, const studies::Suite& suite,
                                   const VehicleParameters& vehicle, const RunOptions& options,
                                   const EngineSettings& settings = {}, bool keep_history = true);
/// `jobs` and `wall_time_s` only label the result (results.json's "jobs", "wall_time_s").
studies::StudyResult assembleRegimes(studies::StudyPlan plan, std::vector<studies::CaseOutcome> outcomes, int jobs,
                                     double wall_time_s);

/// The `cases` governing cases of `study` (the judged cases of smallest normalized margin over the
/// whole suite) rerun on `reference.engine` with `settings` and the integrator of `reference` (its
/// default tolerance unless `reference.relative_tolerance`), over `jobs` threads, judged by the same
/// criteria: per case the governing criterion's value on both engines, their relative difference
/// and both verdicts (studies/RegimeVerification.h). Store it in study.verification to write it
/// into results.json ("verification") and report.md. Throws railcar::ArgumentError (argument
/// "verify_cases") for cases < 1, railcar::Error as runRegimes.
studies::RegimeVerification verifyRegimes(const studies::Suite& suite, const VehicleParameters& vehicle,
                                          const studies::StudyResult& study, const RunOptions& reference,
                                          const EngineSettings& settings = {}, int cases = 3, int jobs = 0);

/// The criterion channels (studies::criterionChannels) of a worst case's history, on its output
/// grid: worst_cases/REGIME.csv of `railcar regimes --out`.
TimeSeries worstCaseHistory(const TimeSeries& history);

/// The folders entries of `railcar regimes --out` (results.json, report.md, figures, worst_cases).
std::vector<std::string> regimesFolderEntries();

/// Throws railcar::Error (input "out") if writeRegimesFolder(dir, ...) would refuse `dir` (a
/// folder holding other files): checked before the runs.
void checkRegimesFolder(const std::string& dir);

/// Writes DIR/results.json (studies::studyJson), DIR/worst_cases/REGIME.csv, then calls
/// `figures(folder)` on the folder being written (it may draw folder/figures; returns why figures
/// are missing, "" when drawn), then DIR/report.md with that note: `railcar regimes --out DIR`'s
/// folder, completely or not at all (output/ResultFolder.h); returns DIR. Needs each regime's
/// worst history (runRegimeCase with keep_history). Throws railcar::Error (a folder of other
/// files is refused).
std::string writeRegimesFolder(const std::string& dir, const studies::StudyResult& r, const studies::Suite& suite,
                               const std::function<std::string(const std::string& folder)>& figures);

}  // namespace railcar
