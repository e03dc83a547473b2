// The public API's service-worthiness study (include/railcar/Regimes.h).
#include "railcar/Regimes.h"

#include <filesystem>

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

studies::StudyResult runRegimes(const studies::Suite& suite, const VehicleParameters& vehicle,
                                const RunOptions& options, const EngineSettings& settings, int jobs,
                                const studies::StudyProgress& progress) {
  studies::StudyOptions so;
  so.engine = options.engine;
  so.engine_settings = settings;
  so.integrator = integratorOptionsFor(options);
  so.jobs = jobs;
  return studies::runStudy(suite, vehicle, so, progress);
}

}  // namespace railcar
