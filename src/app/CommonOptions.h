#pragma once
// Options and helpers shared by the railcar commands: choosing the vehicle,
// scenario, engine and damping, loading them, the integrator options and the
// terminal progress bar. One definition, so every command spells them alike.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/NumberRange.h"
#include "model/VehicleParameters.h"
#include "scenario/Scenario.h"
#include "sim/Simulation.h"

namespace railcar::app {

struct ModelOptions {
  std::string vehicle;                 // empty: models/boxcar70.yaml
  std::string scenario = "rocking";
  std::optional<double> speed_mph;
  std::optional<double> duration_s;
  std::string freight_location;        // empty: the scenario's
  std::string engine = "simbody";     // issue 3: Simbody is the default engine
  std::string damping;                 // empty: the vehicle file's
  std::string carbody;                 // empty: the vehicle file's carbody.model (docs/flexible.md)
  std::string truck_type;              // empty: the vehicle file's damping.truck_type
  std::string closedform_variant = "paper";   // paper | corrected (docs/crosscheck.md)
  std::string track;                   // empty: the scenario's track (docs/track.md)
};

/// Which of the optional model options a command takes (--vehicle and --engine are always
/// there; --scenario, --track and --freight-location unless `scenario` is false).
struct ModelOptionSet {
  bool speed = false;
  bool duration = false;
  bool damping = true;
  bool scenario = true;   // --scenario, --track, --freight-location (false: a command that builds its own runs)
};

/// The one check of every numeric option: a finite number within `range`, else CLI11's error
/// "--opt: expected a number from MIN to MAX UNIT (WHY), got TEXT" (exit 1; NaN passed
/// CLI::PositiveNumber, issue 15). Ranges: scenario/ScenarioBounds.h, railcar/OptionBounds.h.
CLI::Validator checkedNumber(const NumberRange& range);

/// "closedform (the paper's equations, docs/model.md) | simbody (...)": the engine table, for --help.
std::string engineChoices();

void addModelOptions(CLI::App* cmd, ModelOptions& o, ModelOptionSet which);

struct Loaded {
  VehicleParameters vehicle;
  Scenario scenario;
};

/// Loads the vehicle and scenario files and applies the damping, speed, duration
/// and freight-location options (errors name the file and key, or the option).
Loaded loadModel(const ModelOptions& o);
/// The vehicle file of the options with the damping, truck-type and car-body options applied.
VehicleParameters loadVehicleOptions(const ModelOptions& o);

/// The engine settings of the options (--closedform-variant).
EngineSettings engineSettings(const ModelOptions& o);


/// "rigid" | "torsional-two-mass" | "beam" -> the car-body model; throws railcar::Error naming `option`.
CarBodyModel parseCarBodyModel(const std::string& text, const std::string& option);

/// "A,B,..." -> distinct names of engineNames(); throws railcar::Error naming --engines.
std::vector<std::string> parseEngineList(const std::string& text);

struct IntegratorChoice {
  std::string method = "dopri5";
  double step_s = 1.0e-4;
  std::optional<double> rtol;          // empty: the engine's default (defaultRelativeTolerance)
  bool event_location = true;          // --event-location / --no-event-location (docs/numerics.md "Event location")
  bool stick_slip_location = false;    // --locate-stick-slip (IntegratorOptions::locate_stick_slip)
};

/// A study's verification by a reference engine (docs/cli.md "Verification by a reference engine"):
/// --verify-with ENGINE (one of engineNames(); empty: none) and --verify-cases N (1 to 1000).
struct VerifyChoice {
  std::string engine;
  int cases = 3;
};
/// `what`: the cases rerun, e.g. "the sweep's worst cases (largest critical metric)".
void addVerifyOptions(CLI::App* cmd, VerifyChoice& c, const std::string& what, const std::string& where);

void addIntegratorOptions(CLI::App* cmd, IntegratorChoice& c);
/// --event-location (the default) and --no-event-location, setting `locate`.
void addEventLocationOptions(CLI::App* cmd, bool& locate);
/// --locate-stick-slip (off by default), setting `locate` (IntegratorOptions::locate_stick_slip).
void addLocateStickSlipOption(CLI::App* cmd, bool& locate);
/// The options for a run of `engine` with `damping` (the engine's default tolerance for that
/// damping model, defaultRelativeTolerance(engine, damping), unless --rtol is given).
IntegratorOptions integratorOptions(const IntegratorChoice& c, const std::string& engine, DampingModel damping);

/// The steady-state options of run and sweep (--settle-tolerance turns the mode on).
struct SteadyStateChoice {
  std::optional<double> tolerance;     // --settle-tolerance: relative; empty: fixed duration
  int cycles = 5;                      // --settle-cycles
  double max_duration_s = 120.0;       // --max-duration-s
  std::string channel = "carbody_roll_deg";   // --settle-channel
};
void addSteadyStateOptions(CLI::App* cmd, SteadyStateChoice& c);
/// The SteadyStateOptions of the choice (enabled when a tolerance is given); checks the values.
SteadyStateOptions steadyStateOptions(const SteadyStateChoice& c);

/// Draws "[#####-----]  45%  SUFFIX" on stderr, when stderr is a terminal and not `quiet`.
class ProgressBar {
 public:
  explicit ProgressBar(bool quiet);
  bool enabled() const { return enabled_; }
  void draw(double fraction, const std::string& suffix) const;

 private:
  bool enabled_;
};

}  // namespace railcar::app
