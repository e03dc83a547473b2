#pragma once
// railcar's public C++ API (docs/library.md), part 4: the analyses of the commands `static`,
// `modes`, `compare`, `audit` and `sweep` on a loaded model. Results are the analyses' own
// structures (analysis/*.h) with their JSON writers (modesJson, comparisonJson, auditJson,
// sweepJson) giving the commands' files.
#include <string>
#include <vector>

#include "analysis/Audit.h"
#include "analysis/Compare.h"
#include "analysis/Modes.h"
#include "analysis/Spectrum.h"   // channelUnit(): the unit of a channel name
#include "analysis/Sweep.h"
#include "railcar/Run.h"

namespace railcar {

/// The static equilibrium on level track (`railcar static`): coordinates and every channel.
struct StaticState {
  std::string engine;                       // Engine::name()
  Eigen::VectorXd q;                        // the paper's coordinates (in, rad)
  std::vector<std::string> channel_names;   // units in the names
  std::vector<double> channels;             // at rest in the equilibrium, in the order of the names
  /// The value of channel `name`; throws railcar::Error for an unknown channel.
  double channel(const std::string& name) const;
};
StaticState staticState(const Model& model, const std::string& engine_name);

/// The linear modes about the static equilibrium on level track with viscous damping
/// (`railcar modes`): coordinates scaled by the radii of gyration unless `angle_length_in` is given.
struct ModelModes {
  std::string engine;                       // Engine::name()
  analysis::ModesResult modes;
};
ModelModes modelModes(const Model& model, const std::string& engine_name,
                                 std::optional<double> angle_length_in = {});

/// Runs the model with both options (in two threads) and compares every channel (`railcar
/// compare`); the labels are the engines' names.
analysis::Comparison compareRuns(const Model& model, const RunOptions& reference, const RunOptions& other);

/// The acceleration audit of two engines on the model (`railcar audit`).
analysis::AuditResult auditEngines(const Model& model, const std::string& reference, const std::string& other,
                                   const analysis::AuditOptions& options = {});

/// The model's scenario at every speed, runs spread over options.jobs threads (`railcar sweep`).
analysis::SweepResult sweepSpeeds(const Model& model, const std::vector<double>& speeds_mph,
                                  const analysis::SweepOptions& options,
                                  const analysis::SweepProgress& progress = {});

}  // namespace railcar
