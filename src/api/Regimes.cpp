// The public API's service-worthiness study (include/railcar/Regimes.h).
#include "railcar/Regimes.h"

#include <filesystem>

#include "output/CsvWriter.h"
#include "output/ResultFolder.h"
#include "studies/RegimeReport.h"

namespace railcar {

std::string resolveSuitePath(const std::string& arg) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(arg)) return arg;
  if (arg.find('/') == std::string::npos) {
    const std::string p = modelsDirectory() + "/suites/" + arg + ".yaml";
    if (fs::is_regular_file(p)) return p;
  }
  throw ArgumentError("suite", "expected a suite file or a name in " + modelsDirectory() + "/suites, got '" + arg + "'");
}

namespace {

studies::StudyOptions studyOptions(const RunOptions& options, const EngineSettings& settings, int jobs, DampingModel damping) {
  studies::StudyOptions so;
  so.engine = options.engine;
  so.engine_settings = settings;
  so.integrator = integratorOptionsFor(options, damping);
  so.jobs = jobs;
  return so;
}

}  // namespace

studies::StudyResult runRegimes(const studies::Suite& suite, const VehicleParameters& vehicle,
                                const RunOptions& options, const EngineSettings& settings, int jobs,
                                const studies::StudyProgress& progress) {
  return studies::runStudy(suite, vehicle, studyOptions(options, settings, jobs, vehicle.damping.model), progress);
}

studies::StudyPlan planRegimes(const studies::Suite& suite, const VehicleParameters& vehicle, const RunOptions& options,
                               const EngineSettings& settings) {
  return studies::planStudy(suite, vehicle, studyOptions(options, settings, 1, vehicle.damping.model));
}

studies::CaseOutcome runRegimeCase(const studies::StudyPlan& plan, std::size_t i, const studies::Suite& suite,
                                   const VehicleParameters& vehicle, const RunOptions& options,
                                   const EngineSettings& settings, bool keep_history) {
  return studies::runStudyCase(plan, i, suite, vehicle, studyOptions(options, settings, 1, vehicle.damping.model), keep_history);
}

studies::StudyResult assembleRegimes(studies::StudyPlan plan, std::vector<studies::CaseOutcome> outcomes, int jobs,
                                     double wall_time_s) {
  return studies::assembleStudy(std::move(plan), std::move(outcomes), jobs, wall_time_s);
}

studies::RegimeVerification verifyRegimes(const studies::Suite& suite, const VehicleParameters& vehicle,
                                          const studies::StudyResult& study, const RunOptions& reference,
                                          const EngineSettings& settings, int cases, int jobs) {
  return studies::verifyStudy(suite, vehicle, study, studyOptions(reference, settings, jobs, vehicle.damping.model), cases);
}

TimeSeries worstCaseHistory(const TimeSeries& s) {
  const std::vector<std::string>& names = studies::criterionChannels();
  TimeSeries out(names);
  std::vector<double> row(names.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t k = 0; k < row.size(); ++k) row[k] = s.column(names[k])[i];
    out.append(s.time()[i], row);
  }
  return out;
}

std::vector<std::string> regimesFolderEntries() { return {"results.json", "report.md", "figures", "worst_cases"}; }

void checkRegimesFolder(const std::string& dir) { ResultFolder check(dir, regimesFolderEntries()); }

std::string writeRegimesFolder(const std::string& dir, const studies::StudyResult& r, const studies::Suite& suite,
                               const std::function<std::string(const std::string& folder)>& figures) {
  namespace fs = std::filesystem;
  ResultFolder folder(dir, regimesFolderEntries());
  const nlohmann::json j = studies::studyJson(r, suite);
  writeTextFileAtomically(folder.file("results.json"), j.dump(2) + "\n");
  fs::create_directories(folder.file("worst_cases"));
  fs::create_directories(folder.file("figures"));
  for (const studies::RegimeResult& g : r.regimes)
    writeTimeSeriesCsv(worstCaseHistory(g.worst_history), folder.file("worst_cases/" + g.name + ".csv"));
  const std::string note = figures(folder.file(""));
  writeTextFileAtomically(folder.file("report.md"), studies::regimesReportMarkdown(j, note));
  folder.commit();
  return folder.destination();
}

}  // namespace railcar
