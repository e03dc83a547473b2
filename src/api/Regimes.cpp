// The public API's service-worthiness study (include/railcar/Regimes.h).
#include "railcar/Regimes.h"

namespace railcar {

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
