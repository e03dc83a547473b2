#include <cmath>
#include "app/CommonOptions.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include <CLI/CLI.hpp>

#include "railcar/OptionBounds.h"
#include "core/Error.h"
#include "core/NumberText.h"
#include "engines/EngineRegistry.h"
#include "railcar/Model.h"
#include "railcar/Options.h"
#include "model/VehicleLoader.h"
#include "scenario/ScenarioBounds.h"
#include "scenario/ScenarioLoader.h"
#include "track/TrackSpecLoader.h"

namespace railcar::app {

CLI::Validator checkedNumber(const NumberRange& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        double v = 0.0;
        if (parseFiniteNumber(text, v) && range.contains(v)) return {};
        return "expected " + range.expected() + ", got " + text;
      },
      "NUMBER");
}

std::string engineChoices() {
  std::string out;
  for (const EngineInfo& e : engineRegistry()) out += (out.empty() ? "" : " | ") + e.name + " (" + e.description + ")";
  return out;
}

void addModelOptions(CLI::App* cmd, ModelOptions& o, ModelOptionSet which) {
  cmd->add_option("--vehicle", o.vehicle, "vehicle file (default: models/boxcar70.yaml)");
  if (which.scenario) {
    cmd->add_option("--scenario", o.scenario,
                    "scenario name in models/scenarios (rocking, bounce) or a scenario file")
        ->capture_default_str();
    cmd->add_option("--track", o.track,
                    "track instead of the scenario's: a geometry file (*.csv), a track spec file, or a name in "
                    "models/tracks (paper_rocking, class3_random, ...; docs/track.md)");
  }
  if (which.speed)
    cmd->add_option("--speed-mph", o.speed_mph, "car speed, mph (default: the scenario's)")
        ->check(checkedNumber(scenario_bounds::kSpeed));
  if (which.duration)
    cmd->add_option("--duration-s", o.duration_s, "simulated time, s (default: the scenario's)")
        ->check(checkedNumber(scenario_bounds::kDuration));
  if (which.scenario)
    cmd->add_option("--freight-location", o.freight_location,
                    "freight element on the car body: cg | roof | front_floor (default: the scenario's)");
  cmd->add_option("--engine", o.engine, "dynamics engine: " + engineChoices())
      ->check(CLI::IsMember(engineNames()))
      ->capture_default_str();
  const EngineOptionInfo& variant = engineOption("closedform_variant");
  cmd->add_option("--closedform-variant", o.closedform_variant, variant.description)
      ->check(CLI::IsMember(variant.values))
      ->capture_default_str();
  cmd->add_option("--carbody", o.carbody,
                  "car-body model: rigid (the paper's) | torsional-two-mass | beam (simbody only, "
                  "docs/flexible.md); default: the vehicle file's carbody.model")
      ->check(CLI::IsMember({"rigid", "torsional-two-mass", "beam"}));
  if (which.damping)
    cmd->add_option("--damping", o.damping,
                    "truck damping: viscous (C-1 equivalent viscous) | coulomb (SGNFUN) | friction_wedge "
                    "(stick-slip wedges, docs/damping.md); default: the vehicle file's damping.model")
        ->check(CLI::IsMember({"viscous", "coulomb", "friction_wedge"}));
  if (which.damping)
    cmd->add_option("--truck-type", o.truck_type,
                    "wedge arrangement: constant_damped | variable_damped (docs/damping.md); "
                    "default: the vehicle file's damping.truck_type")
        ->check(CLI::IsMember({"constant_damped", "variable_damped"}));
}

VehicleParameters loadVehicleOptions(const ModelOptions& o) {
  VehicleParameters v = loadVehicle(resolveVehiclePath(o.vehicle));
  if (o.damping == "viscous") v.damping.model = DampingModel::Viscous;
  if (o.damping == "coulomb") v.damping.model = DampingModel::Coulomb;
  if (o.damping == "friction_wedge") v.damping.model = DampingModel::FrictionWedge;
  if (o.truck_type == "constant_damped") v.damping.truck_type = TruckType::ConstantDamped;
  if (o.truck_type == "variable_damped") v.damping.truck_type = TruckType::VariableDamped;
  if (!o.carbody.empty()) v.carbody.model = parseCarBodyModel(o.carbody, "--carbody");
  return v;
}

Loaded loadModel(const ModelOptions& o) {
  Loaded l;
  l.vehicle = loadVehicleOptions(o);
  l.scenario = loadScenario(resolveScenarioPath(o.scenario), l.vehicle);
  applyScenarioChanges(l.scenario, {o.speed_mph, o.duration_s, o.freight_location, o.track, std::nullopt}, l.vehicle);
  return l;
}

EngineSettings engineSettings(const ModelOptions& o) { return engineSettingsFor(o.closedform_variant); }

CarBodyModel parseCarBodyModel(const std::string& text, const std::string& option) {
  for (CarBodyModel m : {CarBodyModel::Rigid, CarBodyModel::TorsionalTwoMass, CarBodyModel::Beam})
    if (text == carBodyModelName(m)) return m;
  throw Error(option + ": expected rigid, torsional-two-mass or beam, got '" + text + "'");
}


std::vector<std::string> parseEngineList(const std::string& text) {
  std::vector<std::string> out;
  const auto& known = engineNames();
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string e = text.substr(start, comma - start);
    if (std::find(known.begin(), known.end(), e) == known.end() || std::find(out.begin(), out.end(), e) != out.end())
      throw Error("--engines: expected distinct engines from " + engineNameList() + ", separated by commas; got '" +
                  text + "'");
    out.push_back(e);
    start = comma + 1;
  }
  return out;
}

void addEventLocationOptions(CLI::App* cmd, bool& locate) {
  // two flags rather than CLI11's "!--no-..." form, whose help shows the negated default ({false})
  CLI::Option* on = cmd->add_flag_callback(
      "--event-location", [&locate] { locate = true; },
      "dopri5: end a step at every clearance switch (located on the dense output) and at the rail inputs' "
      "kinks instead of stepping over them; the default (docs/numerics.md \"Event location\")");
  cmd->add_flag_callback("--no-event-location", [&locate] { locate = false; },
                         "dopri5: step over the clearance switches and the rail inputs' kinks (as before issue 16)")
      ->excludes(on);
}

void addVerifyOptions(CLI::App* cmd, VerifyChoice& c, const std::string& what, const std::string& where) {
  cmd->add_option("--verify-with", c.engine,
                  "rerun " + what + " on this engine, e.g. simbody, at its default tolerance (or --rtol), and report "
                  "the differences in " + where + " (docs/cli.md \"Verification by a reference engine\")")
      ->check(CLI::IsMember(engineNames()));
  cmd->add_option("--verify-cases", c.cases, "how many cases --verify-with reruns (default 3)")
      ->check(CLI::Range(static_cast<int>(option_bounds::kVerifyCases.min), static_cast<int>(option_bounds::kVerifyCases.max)));
}

void addIntegratorOptions(CLI::App* cmd, IntegratorChoice& c) {
  cmd->add_option("--integrator", c.method,
                  "rk4 (fixed step, the paper's RUNG) | dopri5 (adaptive Dormand-Prince 5(4))")
      ->check(CLI::IsMember({"rk4", "dopri5"}))
      ->capture_default_str();
  cmd->add_option("--step-s", c.step_s, "RK4 step, s")
      ->check(checkedNumber(option_bounds::kStep))
      ->capture_default_str();
  cmd->add_option("--rtol", c.rtol,
                  "dopri5 relative tolerance (absolute = rtol/100 in in, rad); default: " + defaultToleranceList() +
                      " (docs/performance.md)")
      ->check(checkedNumber(option_bounds::kRtol));
  addEventLocationOptions(cmd, c.event_location);
  addLocateStickSlipOption(cmd, c.stick_slip_location);
}

void addLocateStickSlipOption(CLI::App* cmd, bool& locate) {
  cmd->add_flag("--locate-stick-slip", locate,
                "dopri5 with event location: also end a step at the friction_wedge bristles' branch switches "
                "(slip entered or left, the limit reached; docs/numerics.md \"Event location\"); off by default: "
                "about twice the evaluations for little accuracy (docs/performance.md)");
}

void addSteadyStateOptions(CLI::App* cmd, SteadyStateChoice& c) {
  cmd->add_option("--settle-tolerance", c.tolerance,
                  "steady-state mode: run until the per-cycle amplitude (max - min within one excitation period) "
                  "of --settle-channel changes by less than this fraction of its mean over --settle-cycles cycles, "
                  "or until --max-duration-s (then 'not settled'); e.g. 0.01 (docs/analysis.md)");
  cmd->add_option("--settle-cycles", c.cycles, "steady state: consecutive cycles that must agree")
      ->capture_default_str();
  cmd->add_option("--max-duration-s", c.max_duration_s, "steady state: the longest run, s")->capture_default_str();
  cmd->add_option("--settle-channel", c.channel, "steady state: the channel whose amplitude must settle")
      ->capture_default_str();
}

SteadyStateOptions steadyStateOptions(const SteadyStateChoice& c) {
  return steadyStateOptionsFor(c.tolerance, c.cycles, c.max_duration_s, c.channel);
}

IntegratorOptions integratorOptions(const IntegratorChoice& c, const std::string& engine, DampingModel damping) {
  RunOptions o;
  o.engine = engine;
  o.integrator = parseIntegrator(c.method);
  o.rk4_step_s = c.step_s;
  o.relative_tolerance = c.rtol;
  o.locate_events = c.event_location;
  o.locate_stick_slip = c.stick_slip_location;
  return integratorOptionsFor(o, damping);
}

ProgressBar::ProgressBar(bool quiet) : enabled_(!quiet && isatty(STDERR_FILENO)) {}

void ProgressBar::draw(double fraction, const std::string& suffix) const {
  if (!enabled_) return;
  const int width = 30;
  const int filled = static_cast<int>(fraction * width + 0.5);
  std::fprintf(stderr, "\r[%s%s] %3.0f%%  %s", std::string(filled, '#').c_str(),
               std::string(width - filled, '-').c_str(), 100.0 * fraction, suffix.c_str());
  if (fraction >= 1.0) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace railcar::app
