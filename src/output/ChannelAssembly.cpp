#include "output/ChannelAssembly.h"

#include "core/Error.h"
#include "core/Units.h"
#include "output/Channels.h"

namespace railcar::channels {

void assembleChannels(const ChannelInputs& in, std::vector<double>& out) {
  const double g = units::kGravity_in_per_s2;
  out.clear();
  out.reserve(standardNames().size());
  // coordinates, angles in degrees
  for (std::size_t i = 0; i < coordinateNames().size(); ++i) {
    const bool angle = coordinateNames()[i].find("_deg") != std::string::npos;
    out.push_back(angle ? in.q[i] * units::kDegPerRad : in.q[i]);
  }
  auto F = [&](const std::string& name) { return in.element(name).spring_force_lb; };
  auto clip = [](double x) { return x > 0.0 ? x : 0.0; };
  // CPLATE: net reaction of the plate's two springs, compression positive, 0 while separated
  for (const char* end : {"front", "rear"}) {
    const std::string e = end;
    out.push_back(clip(-(F("cp_" + e + "_left") + F("cp_" + e + "_right"))));
  }
  const char* bearings[4] = {"sb_front_left", "sb_front_right", "sb_rear_left", "sb_rear_right"};
  for (const char* n : bearings) out.push_back(-F(n));                 // DELGAP reactions
  for (const char* n : bearings) out.push_back(in.element(n).g_in);    // side-bearing clearances
  // CAL: lateral force of the truck on the bolster from the lateral springs and the gibs
  // (the paper leaves out the dampers), positive toward +x
  for (const char* end : {"front", "rear"}) {
    const std::string e = end;
    out.push_back(-(F("lat_" + e + "_fwd") + F("lat_" + e + "_aft") - F("gib_" + e + "_left") +
                    F("gib_" + e + "_right")));
  }
  const char* wheels[8] = {"track_front_lead_left", "track_front_lead_right", "track_front_trail_left",
                           "track_front_trail_right", "track_rear_lead_left", "track_rear_lead_right",
                           "track_rear_trail_left", "track_rear_trail_right"};
  for (const char* n : wheels) out.push_back(clip(-F(n)));
  // CAL two-wheel totals: the spring forces summed, then clipped (listing CAL 000679-000688)
  out.push_back(clip(-(F(wheels[0]) + F(wheels[2]))));
  out.push_back(clip(-(F(wheels[1]) + F(wheels[3]))));
  out.push_back(clip(-(F(wheels[4]) + F(wheels[6]))));
  out.push_back(clip(-(F(wheels[5]) + F(wheels[7]))));
  // spring-group compressions from the free length, RF, RR, LF, LR
  for (const char* n : {"bottom_front_right", "bottom_rear_right", "bottom_front_left", "bottom_rear_left"})
    out.push_back(in.travel_to_solid_in - in.element(n).g_in);
  // switches delta1..delta12
  for (const char* n : {"sb_front_left", "sb_front_right", "sb_rear_left", "sb_rear_right", "gib_front_left",
                        "gib_front_right", "gib_rear_left", "gib_rear_right", "bottom_front_left",
                        "bottom_front_right", "bottom_rear_left", "bottom_rear_right"})
    out.push_back(in.element(n).engaged ? 1.0 : 0.0);
  for (double a : in.t5000_accel_in_per_s2) out.push_back(a / g);
  out.push_back(in.cg_lateral_accel_in_per_s2 / g);
  out.push_back(in.cg_vertical_accel_in_per_s2 / g);
  for (double a : in.freight_accel_in_per_s2) out.push_back(a / g);
  out.push_back(in.kinetic_energy_in_lb);
  out.push_back(in.potential_energy_in_lb);
  out.push_back(in.dissipated_energy_in_lb);
  out.push_back(in.input_work_in_lb);
  // lateral track springs: the force on the truck along +x is -F (as the wheel loads above)
  for (const char* n : wheels) out.push_back(-F(std::string("tracklat_") + (n + 6)));
  if (out.size() != standardNames().size())
    throw Error("channels: assembled " + std::to_string(out.size()) + " values for " +
                std::to_string(standardNames().size()) + " channels");
}

}  // namespace railcar::channels
