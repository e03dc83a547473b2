#include "output/SummaryKeys.h"

#include <set>

#include "core/Error.h"

namespace railcar {

const std::vector<SummaryKeyInfo>& summaryKeyTable() {
  static const std::vector<SummaryKeyInfo> table = {
      {SummaryKey::MaxRollPpDeg, "max_roll_pp_deg", "deg", "largest max - min of the car body's roll within any window of pp_window_s (Table 3 row 1)"},
      {SummaryKey::TimeOfMaxRollS, "time_of_max_roll_s", "s", "time at which that largest roll swing completes"},
      {SummaryKey::MaxRollConsecutivePpDeg, "max_roll_consecutive_pp_deg", "deg", "largest roll swing between consecutive turning points"},
      {SummaryKey::MaxCenterplateFrontLb, "max_centerplate_front_lb", "lb", "maximum front center-plate load"},
      {SummaryKey::MaxCenterplateRearLb, "max_centerplate_rear_lb", "lb", "maximum rear center-plate load"},
      {SummaryKey::MaxWheelsFrontLeftLb, "max_wheels_front_left_lb", "lb", "maximum front-left two-wheel load"},
      {SummaryKey::MaxWheelLoadLb, "max_wheel_load_lb", "lb", "maximum over the eight wheel loads"},
      {SummaryKey::MaxBolsterFrontLateralLb, "max_bolster_front_lateral_lb", "lb", "maximum |front bolster lateral force|"},
      {SummaryKey::CenterplateFrontResponseCycles, "centerplate_front_response_cycles", "1", "response cycles of the low-passed front center-plate load (Table 4 row I.c)"},
      {SummaryKey::CenterplateFrontResponseCyclesUnfiltered, "centerplate_front_response_cycles_unfiltered", "1", "the same count on the unfiltered samples"},
      {SummaryKey::CenterplateRearResponseCycles, "centerplate_rear_response_cycles", "1", "response cycles of the low-passed rear center-plate load"},
      {SummaryKey::CenterplateRearResponseCyclesUnfiltered, "centerplate_rear_response_cycles_unfiltered", "1", "the same count on the unfiltered samples"},
      {SummaryKey::FirstCenterplateFrontSeparationS, "first_centerplate_front_separation_s", "s", "first time the front center plate separates; null if never"},
      {SummaryKey::FirstCenterplateRearSeparationS, "first_centerplate_rear_separation_s", "s", "first time the rear center plate separates; null if never"},
      {SummaryKey::FirstCenterplateSeparationS, "first_centerplate_separation_s", "s", "the earlier of the two separations; null if never"},
      {SummaryKey::FirstWheelLiftS, "first_wheel_lift_s", "s", "first time the front-left wheels lift; null if never"},
      {SummaryKey::WheelLiftDurationsS, "wheel_lift_durations_s", "s", "durations of the front-left wheel lifts (low-passed)"},
      {SummaryKey::WheelLiftIntervalsS, "wheel_lift_intervals_s", "s", "those intervals, [[start, end], ...]"},
      {SummaryKey::WheelLiftIntervalsUnfilteredS, "wheel_lift_intervals_unfiltered_s", "s", "the intervals of the unfiltered wheel load <= 0"},
      {SummaryKey::SpringBottomingEvents, "spring_bottoming_events", "1", "per spring group: count, onset times and durations of bottoming (Table 4 row II.a)"},
      {SummaryKey::SpringBottomingEventsUnfiltered, "spring_bottoming_events_unfiltered", "1", "per spring group: engagements of the unfiltered switch"},
      {SummaryKey::IntervalBetweenBottomingsS, "interval_between_bottomings_s", "s", "per spring group: time between consecutive bottomings (Table 4 row II.b)"},
      {SummaryKey::FreightLateralPpG, "freight_lateral_pp_g", "g", "largest max - min of freight_lateral_accel_g within any window of pp_window_s"},
      {SummaryKey::TimeOfMaxFreightLateralPpS, "time_of_max_freight_lateral_pp_s", "s", "time at which that largest swing completes"},
      {SummaryKey::FreightLateralConsecutivePpG, "freight_lateral_consecutive_pp_g", "g", "largest swing of freight_lateral_accel_g between consecutive turning points"},
      {SummaryKey::FreightVerticalPpG, "freight_vertical_pp_g", "g", "largest max - min of freight_vertical_accel_g within any window of pp_window_s"},
      {SummaryKey::TimeOfMaxFreightVerticalPpS, "time_of_max_freight_vertical_pp_s", "s", "time at which that largest swing completes"},
      {SummaryKey::FreightVerticalConsecutivePpG, "freight_vertical_consecutive_pp_g", "g", "largest swing of freight_vertical_accel_g between consecutive turning points"},
      {SummaryKey::FreightLongitudinalPpG, "freight_longitudinal_pp_g", "g", "largest max - min of freight_longitudinal_accel_g within any window of pp_window_s"},
      {SummaryKey::TimeOfMaxFreightLongitudinalPpS, "time_of_max_freight_longitudinal_pp_s", "s", "time at which that largest swing completes"},
      {SummaryKey::FreightLongitudinalConsecutivePpG, "freight_longitudinal_consecutive_pp_g", "g", "largest swing of freight_longitudinal_accel_g between consecutive turning points"},
      {SummaryKey::CarbodyCgLateralPpG, "carbody_cg_lateral_pp_g", "g", "largest max - min of carbody_cg_lateral_accel_g within any window of pp_window_s"},
      {SummaryKey::TimeOfMaxCarbodyCgLateralPpS, "time_of_max_carbody_cg_lateral_pp_s", "s", "time at which that largest swing completes"},
      {SummaryKey::CarbodyCgLateralConsecutivePpG, "carbody_cg_lateral_consecutive_pp_g", "g", "largest swing of carbody_cg_lateral_accel_g between consecutive turning points"},
      {SummaryKey::CarbodyCgVerticalPpG, "carbody_cg_vertical_pp_g", "g", "largest max - min of carbody_cg_vertical_accel_g within any window of pp_window_s"},
      {SummaryKey::TimeOfMaxCarbodyCgVerticalPpS, "time_of_max_carbody_cg_vertical_pp_s", "s", "time at which that largest swing completes"},
      {SummaryKey::CarbodyCgVerticalConsecutivePpG, "carbody_cg_vertical_consecutive_pp_g", "g", "largest swing of carbody_cg_vertical_accel_g between consecutive turning points"},
      {SummaryKey::SteadyState, "steady_state", "", "steady-state mode only: channel, settled, settle_time_s, amplitude, cycle_amplitudes"},
  };
  return table;
}

const char* summaryKeyName(SummaryKey key) { return summaryKeyTable()[static_cast<std::size_t>(key)].name; }

const nlohmann::json& summaryValue(const nlohmann::json& summary, SummaryKey key) {
  const auto it = summary.find(summaryKeyName(key));
  if (it == summary.end()) throw Error(std::string("summary: missing key ") + summaryKeyName(key));
  return *it;
}

double summaryNumber(const nlohmann::json& summary, SummaryKey key, double if_null) {
  const nlohmann::json& v = summaryValue(summary, key);
  return v.is_null() ? if_null : v.get<double>();
}

void checkSummaryKeys(const nlohmann::json& summary, bool steady_state) {
  std::set<std::string> names;
  for (const SummaryKeyInfo& k : summaryKeyTable()) names.insert(k.name);
  for (const auto& item : summary.items())
    if (item.key() != "definitions" && item.key() != "run" && !names.count(item.key()))
      throw Error("summary: key '" + item.key() + "' is not in the table of summary keys (output/SummaryKeys.cpp)");
  for (const SummaryKeyInfo& k : summaryKeyTable())
    if ((k.key != SummaryKey::SteadyState || steady_state) && !summary.contains(k.name))
      throw Error(std::string("summary: the table's key '") + k.name + "' was not written");
}

}  // namespace railcar
