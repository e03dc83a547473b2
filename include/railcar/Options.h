#pragma once
// railcar's public C++ API (docs/library.md), part 7: a run's settings built from the values a user
// gives (names and numbers) and checked, one place for the command line and Python. A bad value
// throws railcar::ArgumentError naming the input by the library's name ("integrator", "rtol",
// "settle_tolerance"); the CLI prints it as its option ("--rtol: ..."), Python as its keyword.
#include <optional>
#include <string>

#include "core/InputSpelling.h"
#include "core/NumberRange.h"
#include "core/NumberText.h"   // roundTripText(): numbers in messages
#include "railcar/OptionBounds.h"
#include "railcar/Run.h"

namespace railcar {

/// Throws ArgumentError(argument, "expected RANGE, got VALUE") unless `range` contains `value`.
void checkArgument(const std::string& argument, double value, const NumberRange& range);

/// "rk4" (fixed step, the paper's RUNG) | "dopri5" (adaptive Dormand-Prince 5(4)); throws
/// ArgumentError (argument "integrator") otherwise.
IntegratorKind parseIntegrator(const std::string& text);
/// "rk4" | "dopri5" (summary.json's run.integrator).
const char* integratorName(IntegratorKind kind);

/// The engine settings of a closed-form variant name (engine option "closedform_variant": paper |
/// corrected, docs/crosscheck.md); throws railcar::Error naming closedform_variant otherwise.
EngineSettings engineSettingsFor(const std::string& closedform_variant);

/// The steady-state options of a run (docs/analysis.md): off without a `tolerance`; with one, run
/// until the per-cycle amplitude of `channel` changes by less than `tolerance` (a fraction in
/// (0, 1)) over `cycles` (2-100) cycles, at most `max_duration_s` (0-3600 s). Throws
/// ArgumentError (argument "settle_tolerance", "settle_cycles" or "max_duration_s").
SteadyStateOptions steadyStateOptionsFor(std::optional<double> tolerance, int cycles = 5,
                                         double max_duration_s = 120.0,
                                         const std::string& channel = "carbody_roll_deg");

}  // namespace railcar
