#include "output/ChannelAssembly.h"

#include "core/Error.h"
#include "core/Units.h"
#include "core/PaperCoordinates.h"
#include "output/Channels.h"

namespace railcar::channels {

namespace {
// indices into channelElementNames()
enum : int {
  kCpFrontLeft = 0, kCpFrontRight, kCpRearLeft, kCpRearRight,
  kSbFrontLeft, kSbFrontRight, kSbRearLeft, kSbRearRight,
  kLatFrontFwd, kLatFrontAft, kLatRearFwd, kLatRearAft,
  kGibFrontLeft, kGibFrontRight, kGibRearLeft, kGibRearRight,
  kWheel0, kBottomFrontLeft = kWheel0 + 8, kBottomFrontRight, kBottomRearLeft, kBottomRearRight,
  kTrackLat0, kEnd = kTrackLat0 + 8
};
static_assert(kEnd == kChannelElements);
}  // namespace

const std::array<const char*, kChannelElements>& channelElementNames() {
  static const std::array<const char*, kChannelElements> names = {
      "cp_front_left", "cp_front_right", "cp_rear_left", "cp_rear_right",
      "sb_front_left", "sb_front_right", "sb_rear_left", "sb_rear_right",
      "lat_front_fwd", "lat_front_aft", "lat_rear_fwd", "lat_rear_aft",
      "gib_front_left", "gib_front_right", "gib_rear_left", "gib_rear_right",
      "track_front_lead_left", "track_front_lead_right", "track_front_trail_left", "track_front_trail_right",
      "track_rear_lead_left", "track_rear_lead_right", "track_rear_trail_left", "track_rear_trail_right",
      "bottom_front_left", "bottom_front_right", "bottom_rear_left", "bottom_rear_right",
      "tracklat_front_lead_left", "tracklat_front_lead_right", "tracklat_front_trail_left", "tracklat_front_trail_right",
      "tracklat_rear_lead_left", "tracklat_rear_lead_right", "tracklat_rear_trail_left", "tracklat_rear_trail_right"};
  return names;
}

void assembleChannels(const ChannelInputs& in, std::vector<double>& out) {
  const double g = units::kGravity_in_per_s2;
  const std::vector<std::string>& names = standardNames();
  out.clear();
  out.reserve(names.size());
  // coordinates, angles in degrees (which ones: from the names, once)
  static const std::array<bool, 27> angle = [] {
    std::array<bool, 27> a{};
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = coordinateNames()[i].find("_deg") != std::string::npos;
    return a;
  }();
  for (std::size_t i = 0; i < angle.size(); ++i) out.push_back(angle[i] ? in.q[i] * units::kDegPerRad : in.q[i]);
  auto F = [&](int k) { return in.elements[k].spring_force_lb; };
  auto clip = [](double x) { return x > 0.0 ? x : 0.0; };
  // CPLATE: net reaction of the plate's two springs, compression positive, 0 while separated
  out.push_back(clip(-(F(kCpFrontLeft) + F(kCpFrontRight))));
  out.push_back(clip(-(F(kCpRearLeft) + F(kCpRearRight))));
  for (int k = kSbFrontLeft; k <= kSbRearRight; ++k) out.push_back(-F(k));                  // DELGAP reactions
  for (int k = kSbFrontLeft; k <= kSbRearRight; ++k) out.push_back(in.elements[k].g_in);    // side-bearing clearances
  // CAL: lateral force of the truck on the bolster from the lateral springs and the gibs
  // (the paper leaves out the dampers), positive toward +x
  out.push_back(-(F(kLatFrontFwd) + F(kLatFrontAft) - F(kGibFrontLeft) + F(kGibFrontRight)));
  out.push_back(-(F(kLatRearFwd) + F(kLatRearAft) - F(kGibRearLeft) + F(kGibRearRight)));
  for (int k = 0; k < 8; ++k) out.push_back(clip(-F(kWheel0 + k)));   // lead/trail left/right, front then rear
  // CAL two-wheel totals: the spring forces summed, then clipped (listing CAL 000679-000688)
  out.push_back(clip(-(F(kWheel0 + 0) + F(kWheel0 + 2))));
  out.push_back(clip(-(F(kWheel0 + 1) + F(kWheel0 + 3))));
  out.push_back(clip(-(F(kWheel0 + 4) + F(kWheel0 + 6))));
  out.push_back(clip(-(F(kWheel0 + 5) + F(kWheel0 + 7))));
  // spring-group compressions from the free length, RF, RR, LF, LR
  for (int k : {kBottomFrontRight, kBottomRearRight, kBottomFrontLeft, kBottomRearLeft})
    out.push_back(in.travel_to_solid_in - in.elements[k].g_in);
  // switches delta1..delta12
  for (int k : {kSbFrontLeft, kSbFrontRight, kSbRearLeft, kSbRearRight, kGibFrontLeft, kGibFrontRight,
                kGibRearLeft, kGibRearRight, kBottomFrontLeft, kBottomFrontRight, kBottomRearLeft, kBottomRearRight})
    out.push_back(in.elements[k].engaged ? 1.0 : 0.0);
  for (double a : in.t5000_accel_in_per_s2) out.push_back(a / g);
  out.push_back(in.cg_lateral_accel_in_per_s2 / g);
  out.push_back(in.cg_vertical_accel_in_per_s2 / g);
  for (double a : in.freight_accel_in_per_s2) out.push_back(a / g);
  out.push_back(in.kinetic_energy_in_lb);
  out.push_back(in.potential_energy_in_lb);
  out.push_back(in.dissipated_energy_in_lb);
  out.push_back(in.input_work_in_lb);
  // lateral track springs: the force on the truck along +x is -F (as the wheel loads above)
  for (int k = 0; k < 8; ++k) out.push_back(-F(kTrackLat0 + k));
  if (out.size() != names.size())
    throw Error("channels: assembled " + std::to_string(out.size()) + " values for " +
                std::to_string(names.size()) + " channels");
}

void assemblePaperStateChannels(ChannelInputs& in, const double* qdd, double kinetic_energy_in_lb,
                                double potential_energy_in_lb, const double* y, std::size_t y_size,
                                bool freight_channels, std::vector<double>& out) {
  using namespace paper;
  constexpr std::size_t kMechanical = 2 * kNumCoordinates;
  in.cg_lateral_accel_in_per_s2 = qdd[X1];
  in.cg_vertical_accel_in_per_s2 = qdd[Z1];
  in.freight_accel_in_per_s2 = {qdd[X6], qdd[Y6], qdd[Z6]};
  in.kinetic_energy_in_lb = kinetic_energy_in_lb;
  in.potential_energy_in_lb = potential_energy_in_lb;
  in.dissipated_energy_in_lb = y_size > kMechanical ? y[kMechanical] : 0.0;
  in.input_work_in_lb = y_size > kMechanical + 1 ? y[kMechanical + 1] : 0.0;
  assembleChannels(in, out);
  if (freight_channels)
    for (int k = 0; k < 3; ++k) out.push_back(qdd[X6 + k] / units::kGravity_in_per_s2);
}

}  // namespace railcar::channels
