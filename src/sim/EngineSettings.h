#pragma once
// Engine settings a command passes to makeEngine() besides the vehicle and scenario.
#include <string>

namespace railcar {

/// Which equations the closed-form engine integrates (docs/crosscheck.md):
///   Paper      the energies of App. A exactly (tools/derive_closedform.py, docs/errata.md);
///   Corrected  the paper's plus the second-order terms of the exact point kinematics that
///              make its linearization agree with the Simbody model's about the static
///              equilibrium (docs/derived-corrections.md).
enum class ClosedFormVariant { Paper, Corrected };

/// "paper" | "corrected".
const char* variantName(ClosedFormVariant v);
/// Parses "paper" | "corrected"; throws railcar::Error naming `what` otherwise.
ClosedFormVariant parseVariant(const std::string& text, const std::string& what);

struct EngineSettings {
  ClosedFormVariant closedform_variant = ClosedFormVariant::Paper;   // --closedform-variant
};

}  // namespace railcar
