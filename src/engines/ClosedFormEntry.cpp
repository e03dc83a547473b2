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
          // the loosest that keeps every channel's peaks within 0.1% of a tight run with event
          // location, rocking and bounce, every damping model (docs/performance.md "Loosest safe
          // tolerance"); 1e-4 fails with Coulomb and friction_wedge damping
          1.0e-5,
          {CarBodyModel::Rigid},
          {{"closedform_variant",
            {variantName(ClosedFormVariant::Paper), variantName(ClosedFormVariant::Corrected)},
            "equations of the closedform engine: paper (App. A exactly) | corrected (plus the second-order "
            "kinematic terms that make it agree with simbody to first order, docs/crosscheck.md)"}},
          &buildClosedForm};
}

}  // namespace railcar::engines
