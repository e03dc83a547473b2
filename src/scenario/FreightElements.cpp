#include "scenario/FreightElements.h"

#include <algorithm>

#include "core/Error.h"
#include "core/InputSpelling.h"
#include "core/YamlReader.h"

namespace railcar {

std::vector<FreightElement> freightElements(const VehicleParameters& v, const Scenario& s) {
  if (!s.freight_elements.empty()) return s.freight_elements;
  FreightElement e;
  e.name = "freight";
  e.weight_lb = v.freight.weight_lb;
  e.stiffness_lb_per_in.fill(v.freight.cushion_stiffness_lb_per_in);
  e.damping_lb_s_per_in.fill(v.freight.cushion_damping_lb_s_per_in);
  e.location = s.freight;
  return {e};
}

std::vector<FreightElement> readFreightElements(yaml::YamlMap& root) {
  std::vector<FreightElement> out;
  for (auto& [name, m] : root.entries("freight_elements")) {
    FreightElement e;
    e.name = name;
    const bool ok_name = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    });
    if (!ok_name)
      root.reportError("freight_elements." + name, "expected a name of lower-case letters, digits and _ (it names the "
                                                   "channels freight_NAME_AXIS_accel_g)");
    e.weight_lb = m.positive("weight_lb", "lb");
    for (int k = 0; k < 3; ++k) {
      const std::string axis = freightAxisNames()[k];
      e.stiffness_lb_per_in[k] = m.nonNegative("stiffness_" + axis + "_lb_per_in", "lb/in");
      e.damping_lb_s_per_in[k] = m.nonNegative("damping_" + axis + "_lb_s_per_in", "lb s/in");
    }
    e.location.name = name;
    e.location.lateral_in = m.number("lateral_in", yaml::Bound::Finite, "in");
    e.location.longitudinal_in = m.number("longitudinal_in", yaml::Bound::Finite, "in");
    e.location.vertical_in = m.number("vertical_in", yaml::Bound::Finite, "in");
    m.finish();
    out.push_back(e);
  }
  return out;
}

std::vector<std::string> freightElementChannelNames(const Scenario& s) {
  std::vector<std::string> names;
  for (const auto& e : s.freight_elements)
    for (const char* axis : freightAxisNames()) names.push_back("freight_" + e.name + "_" + axis + "_accel_g");
  return names;
}

}  // namespace railcar

namespace railcar {

VehicleParameters withSingleFreightElement(const VehicleParameters& v, const Scenario& s, const std::string& engine) {
  if (s.freight_elements.empty()) return v;
  if (s.freight_elements.size() > 1) {
    std::string names;
    for (const auto& e : s.freight_elements) names += (names.empty() ? "" : ", ") + e.name;
    throw Error(engine + ": the scenario " + s.source_file + " lists " + std::to_string(s.freight_elements.size()) +
                " freight elements (" + names + "); the " + engine +
                " engine has the paper's one freight element: use " + spellInput("engine", "simbody"));
  }
  const FreightElement& e = s.freight_elements.front();
  const auto& k = e.stiffness_lb_per_in;
  const auto& c = e.damping_lb_s_per_in;
  if (k[0] != k[1] || k[0] != k[2] || c[0] != c[1] || c[0] != c[2])
    throw Error(engine + ": freight element '" + e.name + "' of " + s.source_file +
                " has a cushion that differs between the axes; the paper's closed form has one KF and one CF: use " +
                spellInput("engine", "simbody"));
  VehicleParameters out = v;
  out.freight.weight_lb = e.weight_lb;
  out.freight.cushion_stiffness_lb_per_in = k[0];
  out.freight.cushion_damping_lb_s_per_in = c[0];
  return out;
}

}  // namespace railcar
