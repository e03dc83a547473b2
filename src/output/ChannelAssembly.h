#pragma once
// The standard channels (output/Channels.h) from an engine's physical
// quantities. Both engines fill a ChannelInputs and call assembleChannels(),
// so every channel means the same thing whichever engine computed it.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace railcar::channels {

/// State of one named element of docs/model.md (cp_front_left, sb_rear_right, ...):
/// its deflection g (in; for a clearance element, the clearance), the spring force
/// k*g along g (0 while a clearance is open; compression negative), and whether a
/// clearance is closed.
struct ElementState {
  double g_in = 0.0;
  double spring_force_lb = 0.0;
  bool engaged = false;
};

/// The elements the standard channels read, in the order of ChannelInputs::elements: center
/// plates, side bearings, lateral suspension (the closed form's lumped pair per side frame),
/// gibs, wheels, bottoming, lateral track springs; the closed-form element names (docs/model.md).
inline constexpr int kChannelElements = 36;
const std::array<const char*, kChannelElements>& channelElementNames();

struct ChannelInputs {
  std::array<double, 27> q{};   // paper coordinates q1..q27 (in, rad)
  /// The state of each element of channelElementNames(), same order (engines map their elements
  /// to this list once, at construction: no look-up by name per sample).
  std::array<ElementState, kChannelElements> elements{};
  double travel_to_solid_in = 0.0;              // TL: spring-group compression = TL - g_bottoming
  /// T5000 points: front/rear vertical, front/rear roof lateral, front/rear floor lateral (in/s^2)
  std::array<double, 6> t5000_accel_in_per_s2{};
  double cg_lateral_accel_in_per_s2 = 0.0;
  double cg_vertical_accel_in_per_s2 = 0.0;
  std::array<double, 3> freight_accel_in_per_s2{};   // lateral, longitudinal, vertical
  double kinetic_energy_in_lb = 0.0;
  double potential_energy_in_lb = 0.0;
  double dissipated_energy_in_lb = 0.0;
  double input_work_in_lb = 0.0;
};

/// Fills `out` with the standard channels, in the order of standardNames().
void assembleChannels(const ChannelInputs& in, std::vector<double>& out);

/// The last part of channels() for the engines whose state is the paper's (closed form, compiled):
/// sets the car body's CG and the freight's accelerations from `qdd` (27 values, paper order,
/// in/s^2 and rad/s^2), the kinetic and potential energies given, the dissipated energy and the
/// input work from the two accumulators after the 54 mechanical states of `y` (0 when `y` has
/// none), calls assembleChannels(), then appends the freight element's three accelerations (g)
/// when `freight_channels` (scenario/FreightElements.h: the scenario names its one element).
void assemblePaperStateChannels(ChannelInputs& in, const double* qdd, double kinetic_energy_in_lb,
                                double potential_energy_in_lb, const double* y, std::size_t y_size,
                                bool freight_channels, std::vector<double>& out);

}  // namespace railcar::channels
