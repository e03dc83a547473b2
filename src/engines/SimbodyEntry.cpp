// The Simbody engine's entry in the engine table: the multibody model. Only the factory of
// simbody/SimbodyEngine.h is named here, so this file needs no Simbody header (docs/simbody.md).
#include "engines/EngineEntries.h"
#include "model/VehicleLoader.h"
#include "simbody/SimbodyEngine.h"

namespace railcar::engines {

namespace {

std::unique_ptr<Engine> buildSimbody(const VehicleParameters& vehicle, const Scenario& scenario,
                                     const EngineSettings&) {
  if (vehicle.carbody.model != CarBodyModel::Rigid) checkCarBodyFlexibility(vehicle);   // also after --carbody
  return simbody::makeSimbodyEngine(vehicle, scenario, vehicle.damping.model);
}

}  // namespace

EngineInfo simbodyEntry() {
  return {"simbody",
          {"simbody"},
          "the multibody model, docs/simbody.md",
          1.0e-5,
          {CarBodyModel::Rigid, CarBodyModel::TorsionalTwoMass, CarBodyModel::Beam},
          {},
          &buildSimbody,
          // stick-slip wedges: the bolsters' vertical mode rings undamped while their wedges slip,
          // and at 1e-5 its phase misses the 0.1% peak criterion (docs/performance.md "Simbody's
          // stick-slip wedges at the default tolerance")
          {{DampingModel::FrictionWedge, 1.0e-6}}};
}

}  // namespace railcar::engines
