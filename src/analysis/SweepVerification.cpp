#include "analysis/SweepVerification.h"

#include "core/InputSpelling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/Error.h"

namespace railcar::analysis {

namespace {

/// The headline metrics compared: the run's peaks and swings (SweepRow), not its cost.
const std::vector<std::pair<const char*, double SweepRow::*>>& headlineMetrics() {
  static const std::vector<std::pair<const char*, double SweepRow::*>> m = {
      {"max_roll_pp_deg", &SweepRow::max_roll_pp_deg},
      {"max_centerplate_lb", &SweepRow::max_centerplate_lb},
      {"max_wheel_load_lb", &SweepRow::max_wheel_load_lb},
      {"min_wheels_front_left_lb", &SweepRow::min_wheels_front_left_lb},
      {"freight_lateral_pp_g", &SweepRow::freight_lateral_pp_g},
      {"freight_vertical_pp_g", &SweepRow::freight_vertical_pp_g},
      {"carbody_cg_lateral_pp_g", &SweepRow::carbody_cg_lateral_pp_g},
      {"carbody_cg_vertical_pp_g", &SweepRow::carbody_cg_vertical_pp_g}};
  return m;
}

double criticalValue(const SweepResult& r, const SweepRow& row) {
  return r.critical_metric == "max_centerplate_lb" ? row.max_centerplate_lb : row.max_roll_pp_deg;
}

}  // namespace

SweepVerification verifySweep(const VehicleParameters& vehicle, const Scenario& scenario, const SweepResult& sweep,
                              const SweepOptions& options, int cases) {
  if (cases < 1) throw ArgumentError("verify_cases", "must be >= 1, got " + std::to_string(cases));
  if (sweep.direction != SweepDirection::Independent)
    throw ArgumentError("verify_with", "verifies independent sweeps only (without " + spellInput("direction") + ")");
  std::vector<const SweepRow*> rows;
  for (const SweepRow& r : sweep.rows) rows.push_back(&r);
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const SweepRow* a, const SweepRow* b) { return criticalValue(sweep, *a) > criticalValue(sweep, *b); });
  rows.resize(std::min<std::size_t>(rows.size(), static_cast<std::size_t>(cases)));
  std::vector<double> speeds;
  for (const SweepRow* r : rows) speeds.push_back(r->speed_mph);
  const SweepResult ref = runSweep(vehicle, scenario, speeds, options);

  SweepVerification v;
  v.engine = ref.engine;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    VerifiedCase c;
    c.speed_mph = rows[k]->speed_mph;
    for (const auto& [key, member] : headlineMetrics()) {
      VerifiedMetric m;
      m.key = key;
      m.value = rows[k]->*member;
      m.reference = ref.rows[k].*member;
      m.rel_diff = std::fabs(m.value - m.reference) / std::max(std::fabs(m.reference), 1e-12);
      if (v.worst_metric.empty() || m.rel_diff > v.max_rel_diff) {
        v.max_rel_diff = m.rel_diff;
        v.worst_speed_mph = c.speed_mph;
        v.worst_metric = key;
      }
      c.metrics.push_back(m);
    }
    v.cases.push_back(c);
  }
  return v;
}

nlohmann::json verificationJson(const SweepVerification& v) {
  nlohmann::json cases = nlohmann::json::array();
  for (const VerifiedCase& c : v.cases) {
    nlohmann::json metrics = nlohmann::json::object();
    for (const VerifiedMetric& m : c.metrics)
      metrics[m.key] = {{"value", m.value}, {"reference", m.reference}, {"rel_diff", m.rel_diff}};
    cases.push_back({{"speed_mph", c.speed_mph}, {"metrics", metrics}});
  }
  return {{"engine", v.engine},
          {"max_rel_diff", v.max_rel_diff},
          {"worst_speed_mph", v.worst_speed_mph},
          {"worst_metric", v.worst_metric},
          {"cases", cases}};
}

std::string formatVerificationTable(const SweepVerification& v, const std::string& sweep_engine) {
  std::string out = "verified with " + v.engine + " (the " + std::to_string(v.cases.size()) +
                    " speeds of largest critical metric): relative differences of " + sweep_engine + "'s\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %12s %12s %12s %12s %12s\n", "mph", "roll_pp", "centerplate", "wheel_max",
                "freight_lat", "worst");
  out += line;
  for (const VerifiedCase& c : v.cases) {
    double worst = 0.0;
    for (const VerifiedMetric& m : c.metrics) worst = std::max(worst, m.rel_diff);
    std::snprintf(line, sizeof line, "%-10.2f %12.2e %12.2e %12.2e %12.2e %12.2e\n", c.speed_mph, c.metrics[0].rel_diff,
                  c.metrics[1].rel_diff, c.metrics[2].rel_diff, c.metrics[4].rel_diff, worst);
    out += line;
  }
  std::snprintf(line, sizeof line, "largest: %.3g (%s at %.2f mph)\n", v.max_rel_diff, v.worst_metric.c_str(),
                v.worst_speed_mph);
  out += line;
  return out;
}

}  // namespace railcar::analysis
