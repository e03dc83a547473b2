// The compiled engine's entry in the engine table: the Simbody model's exact equations,
// generated (tools/derive_compiled.py) and compiled, docs/compiled.md.
#include "compiled/CompiledModel.h"
#include "engines/EngineEntries.h"

namespace railcar::engines {

namespace {

std::unique_ptr<Engine> buildCompiled(const VehicleParameters& vehicle, const Scenario& scenario,
                                      const EngineSettings&) {
  return std::make_unique<compiled::CompiledModel>(vehicle, scenario, vehicle.damping.model);
}

}  // namespace

EngineInfo compiledEntry() {
  return {"compiled",
          {"compiled"},
          "the simbody model's exact equations, generated and compiled, docs/compiled.md",
          // the Simbody model's physics: its default tolerance meets the criterion (docs/compiled.md)
          1.0e-5,
          {CarBodyModel::Rigid},
          {},
          &buildCompiled};
}

}  // namespace railcar::engines
