#include "studies/CriterionQuantity.h"

#include <algorithm>

#include "analysis/LateralToVertical.h"
#include "core/Error.h"
#include "core/NumberText.h"

namespace railcar::studies {

namespace {

const std::vector<std::string>& wheelNames() {
  static const std::vector<std::string> w = {"front_lead_left", "front_lead_right", "front_trail_left",
                                             "front_trail_right", "rear_lead_left",  "rear_lead_right",
                                             "rear_trail_left", "rear_trail_right"};
  return w;
}
const std::vector<std::string>& sideNames() {
  static const std::vector<std::string> s = {"front_left", "front_right", "rear_left", "rear_right"};
  return s;
}
// spring-group channels spring_<group>_compression_in, Channels.h order
const std::vector<std::string>& springGroupNames() {
  static const std::vector<std::string> g = {"front_right", "rear_right", "front_left", "rear_left"};
  return g;
}
const std::vector<std::string>& bearingNames() {
  static const std::vector<std::string> b = {"front_left", "front_right", "rear_left", "rear_right"};
  return b;
}
// (component, channel) of the acceleration quantities
using Components = std::vector<std::pair<std::string, std::string>>;
const Components& carbodyVertical() {
  static const Components c = {{"front", "carbody_front_vertical_accel_g"},
                               {"rear", "carbody_rear_vertical_accel_g"},
                               {"cg", "carbody_cg_vertical_accel_g"}};
  return c;
}
const Components& carbodyLateral() {
  static const Components c = {{"front_roof", "carbody_front_roof_lateral_accel_g"},
                               {"rear_roof", "carbody_rear_roof_lateral_accel_g"},
                               {"front_floor", "carbody_front_floor_lateral_accel_g"},
                               {"rear_floor", "carbody_rear_floor_lateral_accel_g"},
                               {"cg", "carbody_cg_lateral_accel_g"}};
  return c;
}

std::string wheelV(const std::string& w) { return "wheel_" + w + "_lb"; }
std::string wheelL(const std::string& w) { return "wheel_" + w + "_lateral_lb"; }
std::string sideV(const std::string& s) { return "wheels_" + s + "_lb"; }

const std::vector<double>& column(const TimeSeries& dense, const std::string& name) {
  RAILCAR_CHECK(dense.has(name), "criteria", "the run has no dense channel '" + name + "'");
  return dense.column(name);
}
double staticValue(const StaticReference& ref, const std::string& name) {
  const auto it = ref.values.find(name);
  RAILCAR_CHECK(it != ref.values.end(), "criteria", "no static value of '" + name + "'");
  return it->second;
}
double positiveStatic(const StaticReference& ref, const std::string& name) {
  const double v = staticValue(ref, name);
  if (!(v > 0.0))
    throw Error("criteria: the static " + name + " on level track is " + roundTripText(v) +
                " (expected a positive load): the car does not stand on all its wheels");
  return v;
}
std::vector<double> scaled(const std::vector<double>& x, double offset, double divisor) {
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = (x[i] - offset) / divisor;
  return y;
}
std::vector<double> sum(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> y(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) y[i] = a[i] + b[i];
  return y;
}

}  // namespace

const std::vector<std::pair<std::string, Evaluation>>& evaluationKeywords() {
  static const std::vector<std::pair<std::string, Evaluation>> k = {
      {"peak", Evaluation::Peak},
      {"maximum", Evaluation::Maximum},
      {"minimum", Evaluation::Minimum},
      {"peak_to_peak", Evaluation::PeakToPeak},
      {"window_minimum", Evaluation::WindowMinimum},
      {"window_maximum", Evaluation::WindowMaximum},
      {"longest_interval", Evaluation::LongestInterval}};
  return k;
}

std::string evaluationName(Evaluation e) {
  for (const auto& k : evaluationKeywords())
    if (k.second == e) return k.first;
  return "?";
}
bool isLowerLimit(Evaluation e) { return e == Evaluation::Minimum || e == Evaluation::WindowMinimum; }
bool needsWindow(Evaluation e) { return e == Evaluation::WindowMinimum || e == Evaluation::WindowMaximum; }

const std::vector<QuantityDefinition>& criterionQuantities() {
  using E = Evaluation;
  static const std::vector<QuantityDefinition> q = {
      {"carbody_roll_deg", "deg", "car-body roll angle carbody_roll_deg", {E::PeakToPeak, E::Peak}, false},
      {"wheel_load_fraction", "1",
       "each wheel's vertical load over its static load on level track (8 wheels)",
       {E::Minimum, E::WindowMinimum, E::Maximum, E::WindowMaximum}, false},
      {"truck_side_load_fraction", "1",
       "each truck side's vertical load (its two wheels) over its static load on level track (4 sides)",
       {E::Minimum, E::WindowMinimum, E::Maximum, E::WindowMaximum}, false},
      {"wheel_lv", "1",
       "each wheel's |lateral track-spring force| over its vertical load, V floored at v_floor_fraction x static (8 wheels)",
       {E::Maximum, E::WindowMaximum}, true},
      {"truck_side_lv", "1",
       "each truck side's |sum of its two wheels' lateral forces| over their summed vertical load, floored likewise (4 sides)",
       {E::Maximum, E::WindowMaximum}, true},
      {"suspension_travel_fraction", "1",
       "each spring group's compression beyond static over its reserve to solid, (c - c_static) / (TL - c_static); 1 = solid (4 groups)",
       {E::Maximum, E::WindowMaximum, E::Minimum}, false},
      {"centerplate_separation", "s",
       "each center plate's vertical reaction; longest_interval: the longest separation (reaction <= 0) (2 plates)",
       {E::LongestInterval}, false},
      {"sidebearing_load_lb", "lb", "each side bearing's reaction (4 bearings)", {E::Maximum, E::WindowMaximum}, false},
      {"carbody_vertical_accel_g", "g", "car-body vertical acceleration at the ends (T5000) and the CG",
       {E::Peak, E::PeakToPeak, E::WindowMaximum}, false},
      {"carbody_lateral_accel_g", "g", "car-body lateral acceleration at the ends, roof and floor (T5000), and the CG",
       {E::Peak, E::PeakToPeak, E::WindowMaximum}, false},
      {"freight_vertical_accel_g", "g", "absolute vertical acceleration of the freight element", {E::Peak, E::PeakToPeak}, false},
      {"freight_lateral_accel_g", "g", "absolute lateral acceleration of the freight element", {E::Peak, E::PeakToPeak}, false},
      {"freight_longitudinal_accel_g", "g", "absolute longitudinal acceleration of the freight element",
       {E::Peak, E::PeakToPeak}, false},
  };
  return q;
}

const QuantityDefinition* findQuantity(const std::string& name) {
  for (const auto& q : criterionQuantities())
    if (q.name == name) return &q;
  return nullptr;
}

std::vector<std::string> quantityNames() {
  std::vector<std::string> n;
  for (const auto& q : criterionQuantities()) n.push_back(q.name);
  return n;
}

const std::vector<std::string>& criterionChannels() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> n = {"carbody_roll_deg", "centerplate_front_lb", "centerplate_rear_lb"};
    for (const auto& w : wheelNames()) {
      n.push_back(wheelV(w));
      n.push_back(wheelL(w));
    }
    for (const auto& s : sideNames()) n.push_back(sideV(s));
    for (const auto& g : springGroupNames()) n.push_back("spring_" + g + "_compression_in");
    for (const auto& b : bearingNames()) n.push_back("sidebearing_" + b + "_lb");
    for (const auto& c2 : carbodyVertical()) n.push_back(c2.second);
    for (const auto& c2 : carbodyLateral()) n.push_back(c2.second);
    for (const char* a : {"freight_vertical_accel_g", "freight_lateral_accel_g", "freight_longitudinal_accel_g"})
      n.push_back(a);
    return n;
  }();
  return c;
}

std::vector<ComponentSignal> quantitySignals(const std::string& quantity, const TimeSeries& dense,
                                             const StaticReference& ref, double floor_fraction) {
  std::vector<ComponentSignal> out;
  auto channels = [&](const Components& list) {
    for (const auto& c : list) out.push_back({c.first, column(dense, c.second)});
  };
  if (quantity == "carbody_roll_deg") {
    out.push_back({"carbody", column(dense, "carbody_roll_deg")});
  } else if (quantity == "wheel_load_fraction") {
    for (const auto& w : wheelNames())
      out.push_back({w, scaled(column(dense, wheelV(w)), 0.0, positiveStatic(ref, wheelV(w)))});
  } else if (quantity == "truck_side_load_fraction") {
    for (const auto& s : sideNames())
      out.push_back({s, scaled(column(dense, sideV(s)), 0.0, positiveStatic(ref, sideV(s)))});
  } else if (quantity == "wheel_lv") {
    for (const auto& w : wheelNames())
      out.push_back({w, analysis::lateralToVertical(column(dense, wheelL(w)), column(dense, wheelV(w)),
                                                    floor_fraction * positiveStatic(ref, wheelV(w)))});
  } else if (quantity == "truck_side_lv") {
    for (const auto& s : sideNames()) {
      const std::string end = s.substr(0, s.find('_')), side = s.substr(s.find('_') + 1);
      const std::string lead = end + "_lead_" + side, trail = end + "_trail_" + side;
      out.push_back({s, analysis::lateralToVertical(sum(column(dense, wheelL(lead)), column(dense, wheelL(trail))),
                                                    sum(column(dense, wheelV(lead)), column(dense, wheelV(trail))),
                                                    floor_fraction * positiveStatic(ref, sideV(s)))});
    }
  } else if (quantity == "suspension_travel_fraction") {
    for (const auto& g : springGroupNames()) {
      const std::string name = "spring_" + g + "_compression_in";
      const double c0 = staticValue(ref, name), reserve = ref.travel_to_solid_in - c0;
      if (!(reserve > 0.0))
        throw Error("criteria: " + name + " is " + roundTripText(c0) + " in at rest, not short of the travel to solid (" +
                    roundTripText(ref.travel_to_solid_in) + " in): no reserve to judge");
      out.push_back({g, scaled(column(dense, name), c0, reserve)});
    }
  } else if (quantity == "centerplate_separation") {
    for (const char* e : {"front", "rear"})
      out.push_back({e, column(dense, std::string("centerplate_") + e + "_lb")});
  } else if (quantity == "sidebearing_load_lb") {
    for (const auto& b : bearingNames()) out.push_back({b, column(dense, "sidebearing_" + b + "_lb")});
  } else if (quantity == "carbody_vertical_accel_g") {
    channels(carbodyVertical());
  } else if (quantity == "carbody_lateral_accel_g") {
    channels(carbodyLateral());
  } else if (quantity == "freight_vertical_accel_g" || quantity == "freight_lateral_accel_g" ||
             quantity == "freight_longitudinal_accel_g") {
    out.push_back({"freight", column(dense, quantity)});
  } else {
    throw Error("criteria: unknown quantity '" + quantity + "'");
  }
  return out;
}

}  // namespace railcar::studies
