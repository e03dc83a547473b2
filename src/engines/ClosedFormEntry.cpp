// The closed-form engine's entry in the engine table: the paper's hand-derived equations.
#include "closedform/ClosedFormModel.h"
#include "core/Error.h"
#include "core/InputSpelling.h"
#include "engines/EngineEntries.h"

namespace railcar::engines {

namespace {

std::unique_ptr<Engine> buildClosedForm(const VehicleParameters& vehicle, const Scenario& scenario,
                                        const EngineSettings& settings) {
  // the paper's equations know the rigid car body only (docs/flexible.md)
  if (vehicle.carbody.model != CarBodyModel::Rigid)
    throw InputError(vehicle.source_file, "carbody.model",
                     std::string("the closedform engine models the rigid car body only, got ") +
                         carBodyModelName(vehicle.carbody.model) +
                         " (from the file or " + spellInput("carbody") + "; use " + spellInput("engine", "simbody") + ", or " +
                         spellInput("carbody", "rigid") + ")");
  closedform::ClosedFormOptions options{vehicle.damping.model, settings.closedform_variant};
  return std::make_unique<closedform::ClosedFormModel>(vehicle, scenario, options);
}

}  // namespace

EngineInfo closedformEntry() {
  return {"closedform",
          {"closedform", "closedform-corrected"},
          "the paper's equations, docs/model.md",
          // its cost hardly depends on the tolerance (docs/performance.md)
          1.0e-7,
          {CarBodyModel::Rigid},
          {{"closedform_variant",
            {variantName(ClosedFormVariant::Paper), variantName(ClosedFormVariant::Corrected)},
            "equations of the closedform engine: paper (App. A exactly) | corrected (plus the second-order "
            "kinematic terms that make it agree with simbody to first order, docs/crosscheck.md)"}},
          &buildClosedForm};
}

}  // namespace railcar::engines
