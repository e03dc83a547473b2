#include "app/AuditCommand.h"

#include "railcar/OptionBounds.h"

#include <algorithm>
#include <iostream>

#include <CLI/CLI.hpp>

#include "analysis/Audit.h"
#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "sim/Simulation.h"

namespace railcar::app {

std::pair<std::string, std::string> parseEnginePair(const std::string& text) {
  const std::vector<std::string> engines = parseEngineList(text);
  if (engines.size() != 2) throw Error("--engines: expected REFERENCE,OTHER (two engines), got '" + text + "'");
  return {engines[0], engines[1]};
}

CLI::App* addAuditCommand(CLI::App& app, AuditOptions& o) {
  auto* cmd = app.add_subcommand(
      "audit", "compare two engines' accelerations at random states near the static equilibrium, per "
               "degree of freedom, with the force groups responsible (docs/crosscheck.md)");
  addModelOptions(cmd, o.model, ModelOptionSet{/*speed=*/true, /*duration=*/false, /*damping=*/true});
  cmd->remove_option(cmd->get_option("--engine"));
  cmd->add_option("--engines", o.engines, "REFERENCE,OTHER engines")->capture_default_str();
  cmd->add_option("--states", o.states, "random states")->check(checkedNumber(option_bounds::kAuditStates))->capture_default_str();
  cmd->add_option("--amplitude", o.amplitude, "perturbation of every q (in, rad) and qdot (in/s, rad/s)")
      ->check(checkedNumber(option_bounds::kAuditAmplitude))
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "random seed")->capture_default_str();
  cmd->add_flag("--first-order", o.first_order,
                "compare only the odd part of the responses, (a(q0+dq) - a(q0-dq))/2: the linearized "
                "difference, without the second-order terms");
  cmd->add_flag("--json", o.json, "print JSON");
  return cmd;
}

int runAuditCommand(const AuditOptions& o) {
  const auto [a, b] = parseEnginePair(o.engines);
  const Loaded l = loadModel(o.model);
  // the stick-slip wedges carry bristle states (both engines, docs/damping.md D7) the audit's
  // (q, qdot) do not set: no like-for-like audit
  if (l.vehicle.damping.model == DampingModel::FrictionWedge)
    throw Error("--damping: the audit compares viscous or coulomb wedges; friction_wedge (stick-slip, with "
                "internal bristle states) has no like-for-like acceleration audit");
  auto ref = makeEngine(a, l.vehicle, l.scenario, engineSettings(o.model));
  auto other = makeEngine(b, l.vehicle, l.scenario, engineSettings(o.model));
  analysis::AuditOptions ao;
  ao.states = o.states;
  ao.amplitude = o.amplitude;
  ao.seed = o.seed;
  ao.first_order = o.first_order;
  const analysis::AuditResult r = analysis::runAudit(*ref, *other, ao);
  if (o.json)
    std::cout << analysis::auditJson(r).dump(2) << "\n";
  else
    std::cout << analysis::formatAuditTable(r);
  return 0;
}

}  // namespace railcar::app
