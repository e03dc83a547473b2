#pragma once
// Which elements of the model switch at zero deflection (docs/model.md "Element laws"): the
// clearances (side bearings delta1-4, gibs delta5-8, spring bottoming delta9-12) always, the
// center plates and wheels when their contact law is compression_only (they separate). Their
// deflections are the witness functions of event location (docs/numerics.md "Event location").
#include <string>

#include "model/VehicleParameters.h"

namespace railcar {

/// `element` is a closed-form element name (sb_front_left, cp_rear_right, track_front_lead_left...).
inline bool switchesAtZeroDeflection(const std::string& element, const VehicleParameters& v) {
  auto starts = [&element](const char* prefix) { return element.rfind(prefix, 0) == 0; };
  if (starts("sb_") || starts("gib_") || starts("bottom_")) return true;
  if (starts("cp_")) return v.centerplate.contact == ContactLaw::CompressionOnly;
  if (starts("track_")) return v.track.wheel_contact == ContactLaw::CompressionOnly;
  return false;
}

}  // namespace railcar
