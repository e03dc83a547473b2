// A run's settings from a user's values (include/railcar/Options.h).
#include "railcar/Options.h"

#include <cmath>

#include "core/NumberText.h"

namespace railcar {

void checkArgument(const std::string& argument, double value, const NumberRange& range) {
  if (!range.contains(value)) throw ArgumentError(argument, "expected " + range.expected() + ", got " + roundTripText(value));
}

IntegratorKind parseIntegrator(const std::string& text) {
  if (text == "rk4") return IntegratorKind::RK4;
  if (text == "dopri5") return IntegratorKind::DormandPrince45;
  throw ArgumentError("integrator", "expected rk4 or dopri5, got '" + text + "'");
}

const char* integratorName(IntegratorKind kind) { return kind == IntegratorKind::RK4 ? "rk4" : "dopri5"; }

EngineSettings engineSettingsFor(const std::string& closedform_variant) {
  EngineSettings s;
  s.closedform_variant = parseVariant(closedform_variant, "closedform_variant");
  return s;
}

SteadyStateOptions steadyStateOptionsFor(std::optional<double> tolerance, int cycles, double max_duration_s,
                                         const std::string& channel) {
  SteadyStateOptions o;
  if (!tolerance) return o;
  if (!(std::isfinite(*tolerance) && *tolerance > 0.0 && *tolerance < 1.0))
    throw ArgumentError("settle_tolerance", "expected a fraction in (0, 1), got " + roundTripText(*tolerance));
  if (cycles < 2 || cycles > 100)
    throw ArgumentError("settle_cycles", "expected 2 to 100 cycles, got " + std::to_string(cycles));
  if (!(std::isfinite(max_duration_s) && max_duration_s > 0.0 && max_duration_s <= 3600.0))
    throw ArgumentError("max_duration_s", "expected a duration in (0, 3600] s, got " + roundTripText(max_duration_s));
  o.enabled = true;
  o.tolerance = *tolerance;
  o.cycles = cycles;
  o.max_duration_s = max_duration_s;
  o.channel = channel;
  return o;
}

}  // namespace railcar
