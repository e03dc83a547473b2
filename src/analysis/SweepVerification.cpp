#include "analysis/SweepVerification.h"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <utility>

#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "scenario/ScenarioLoader.h"
#include "track/MeasuredTrack.h"
#include "validation/Parallel.h"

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

/// The value of the sweep's critical metric (SweepResult::critical_metric) in a row.
double criticalValue(const SweepResult& r, const SweepRow& row) {
  if (r.critical_metric == "steady_amplitude") return row.steady_amplitude;
  return r.critical_metric == "max_centerplate_lb" ? row.max_centerplate_lb : row.max_roll_pp_deg;
}

/// A run of the sweep that may be rerun: its row, its branch and the state it started from.
struct Candidate {
  const SweepRow* row = nullptr;
  std::string branch;
  std::optional<Eigen::VectorXd> start;
};

std::vector<Candidate> candidates(const SweepResult& sweep) {
  std::vector<Candidate> out;
  if (sweep.direction == SweepDirection::Independent) {
    for (const SweepRow& r : sweep.rows) out.push_back({&r, "", std::nullopt});
    return out;
  }
  auto add = [&](const std::vector<SweepRow>& rows, const std::vector<Eigen::VectorXd>& starts, const char* name) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::optional<Eigen::VectorXd> start;
      if (i < starts.size() && starts[i].size() > 0) start = starts[i];
      out.push_back({&rows[i], name, start});
    }
  };
  add(sweep.up, sweep.up_start, "up");
  add(sweep.down, sweep.down_start, "down");
  return out;
}

}  // namespace

SweepVerification verifySweep(const VehicleParameters& vehicle, const Scenario& scenario, const SweepResult& sweep,
                              const SweepOptions& options, int cases) {
  if (cases < 1) throw ArgumentError("verify_cases", "must be >= 1, got " + std::to_string(cases));
  std::vector<Candidate> picks = candidates(sweep);
  std::stable_sort(picks.begin(), picks.end(), [&](const Candidate& a, const Candidate& b) {
    return criticalValue(sweep, *a.row) > criticalValue(sweep, *b.row);
  });
  picks.resize(std::min<std::size_t>(picks.size(), static_cast<std::size_t>(cases)));
  const bool continuing = sweep.direction != SweepDirection::Independent;
  Scenario shared = scenario;   // a measured track's file read once (as runSweep does)
  shareMeasuredTracks(shared.track);
  SweepVerification v;   // the engine's own name labels it; an unknown name fails before the runs
  v.engine = makeEngine(options.engine, vehicle, shared, options.engine_settings)->name();
  std::vector<SweepRow> ref(picks.size());
  validation::parallelFor(picks.size(), options.jobs, [&](std::size_t k) {
    Scenario sc = shared;
    applyScenarioOverrides(sc, picks[k].row->speed_mph, options.duration_s, "", vehicle);
    ref[k] = runSweepCase(vehicle, sc, picks[k].row->speed_mph, options, picks[k].start, continuing);
  });

  for (std::size_t k = 0; k < picks.size(); ++k) {
    VerifiedCase c;
    c.speed_mph = picks[k].row->speed_mph;
    c.branch = picks[k].branch;
    for (const auto& [key, member] : headlineMetrics()) {
      const VerifiedMetric m = verifiedMetric(key, picks[k].row->*member, ref[k].*member);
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
  using K = VerificationKey;
  auto key = verificationKeyName;
  nlohmann::json cases = nlohmann::json::array();
  for (const VerifiedCase& c : v.cases) {
    nlohmann::json metrics = nlohmann::json::object();
    for (const VerifiedMetric& m : c.metrics) metrics[m.key] = verifiedMetricJson(m);
    nlohmann::json jc = {{key(K::SpeedMph), c.speed_mph}, {key(K::Metrics), metrics}};
    if (!c.branch.empty()) jc[key(K::Branch)] = c.branch;
    cases.push_back(jc);
  }
  return {{key(K::Engine), v.engine},
          {key(K::MaxRelDiff), v.max_rel_diff},
          {key(K::WorstSpeedMph), v.worst_speed_mph},
          {key(K::WorstMetric), v.worst_metric},
          {key(K::Cases), cases}};
}

std::string formatVerificationTable(const SweepVerification& v, const std::string& sweep_engine) {
  std::string out = "verified with " + v.engine + " (the " + std::to_string(v.cases.size()) +
                    " runs of largest critical metric): relative differences of " + sweep_engine + "'s\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %-6s %12s %12s %12s %12s %12s\n", "mph", "branch", "roll_pp", "centerplate",
                "wheel_max", "freight_lat", "worst");
  out += line;
  for (const VerifiedCase& c : v.cases) {
    double worst = 0.0;
    for (const VerifiedMetric& m : c.metrics) worst = std::max(worst, m.rel_diff);
    std::snprintf(line, sizeof line, "%-10.2f %-6s %12.2e %12.2e %12.2e %12.2e %12.2e\n", c.speed_mph,
                  c.branch.empty() ? "-" : c.branch.c_str(), c.metrics[0].rel_diff, c.metrics[1].rel_diff,
                  c.metrics[2].rel_diff, c.metrics[4].rel_diff, worst);
    out += line;
  }
  std::snprintf(line, sizeof line, "largest: %.3g (%s at %.2f mph)\n", v.max_rel_diff, v.worst_metric.c_str(),
                v.worst_speed_mph);
  out += line;
  return out;
}

}  // namespace railcar::analysis
