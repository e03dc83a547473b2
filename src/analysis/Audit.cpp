#include "analysis/Audit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "core/Error.h"
#include "core/InputSpelling.h"
#include "output/Channels.h"
#include "sim/ForceGroups.h"

namespace railcar::analysis {

namespace {

std::string dofName(const std::string& coordinate) {
  return coordinate.substr(0, coordinate.rfind('_'));   // drop the unit: the audit compares accelerations
}

/// Perturbation responses of one engine: a(q0 + dq, dqd) - a(q0, 0), for every state,
/// with everything on and with each force group off in turn.
struct Responses {
  std::vector<Eigen::VectorXd> full;                        // [state]
  std::vector<std::vector<Eigen::VectorXd>> without_group;  // [group][state]
  double static_accel = 0.0;
};

Responses responses(Engine& e, const std::vector<Eigen::VectorXd>& dq, const std::vector<Eigen::VectorXd>& dqd,
                    bool first_order) {
  const RailInputs level{};
  const Eigen::VectorXd q0 = e.staticEquilibrium(level);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q0.size());
  Responses r;
  auto run = [&](std::vector<Eigen::VectorXd>& out) {
    const Eigen::VectorXd a0 = e.accelerationsAt(q0, zero, level);
    for (std::size_t k = 0; k < dq.size(); ++k) {
      const Eigen::VectorXd plus = e.accelerationsAt(q0 + dq[k], dqd[k], level);
      out.push_back(first_order ? Eigen::VectorXd(0.5 * (plus - e.accelerationsAt(q0 - dq[k], -dqd[k], level)))
                                : Eigen::VectorXd(plus - a0));
    }
    return a0;
  };
  r.static_accel = run(r.full).lpNorm<Eigen::Infinity>();
  for (const std::string& g : forceGroups()) {
    e.setForceGroupEnabled(g, false);
    r.without_group.emplace_back();
    run(r.without_group.back());
    e.setForceGroupEnabled(g, true);
  }
  return r;
}

}  // namespace

AuditResult runAudit(Engine& reference, Engine& other, const AuditOptions& o) {
  RAILCAR_CHECK(o.states >= 1, "audit", spellInput("states") + " must be >= 1, got " + std::to_string(o.states));
  RAILCAR_CHECK(std::isfinite(o.amplitude) && o.amplitude > 0.0, "audit",
                spellInput("amplitude") + " must be a positive number");
  RAILCAR_CHECK(reference.numCoordinates() == other.numCoordinates(), "audit", "the engines have different coordinates");
  const int n = reference.numCoordinates();
  const std::vector<std::string> names = reference.coordinateNames();
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<Eigen::VectorXd> dq, dqd;
  for (int k = 0; k < o.states; ++k) {
    Eigen::VectorXd a(n), b(n);
    for (int i = 0; i < n; ++i) a[i] = o.amplitude * U(rng);
    for (int i = 0; i < n; ++i) b[i] = o.amplitude * U(rng);
    dq.push_back(a);
    dqd.push_back(b);
  }
  const Responses ra = responses(reference, dq, dqd, o.first_order), rb = responses(other, dq, dqd, o.first_order);
  // a non-finite acceleration would vanish in std::max below and report "max rel diff 0", a false
  // pass (issue 15)
  for (const Responses* r : {&ra, &rb})
    for (int k = 0; k < o.states; ++k)
      for (int i = 0; i < n; ++i)
        if (!std::isfinite(r->full[k][i]))
          throw Error("audit: the " + std::string(r == &ra ? reference.name() : other.name()) +
                      " engine's acceleration of " + names[i] + " is not finite at random state " +
                      std::to_string(k + 1) + " (amplitude " + std::to_string(o.amplitude) +
                      "): the state is outside the model's range; use a smaller " + spellInput("amplitude"));

  AuditResult res;
  res.reference = reference.name();
  res.other = other.name();
  res.options = o;
  res.reference_static_accel = ra.static_accel;
  res.other_static_accel = rb.static_accel;
  const auto& groups = forceGroups();
  for (int i = 0; i < n; ++i) {
    DofAudit d;
    d.dof = dofName(names[i]);
    double diff = 0.0;
    for (int k = 0; k < o.states; ++k) {
      d.scale = std::max(d.scale, std::fabs(ra.full[k][i]));
      diff = std::max(diff, std::fabs(rb.full[k][i] - ra.full[k][i]));
    }
    const double norm = d.scale > 0.0 ? d.scale : 1.0;
    d.rel_diff = diff / norm;
    // each group's share of the difference: (its acceleration in b) - (its acceleration in a)
    std::vector<GroupShare> shares;
    std::vector<double> rest(o.states, 0.0);
    for (int k = 0; k < o.states; ++k) rest[k] = rb.full[k][i] - ra.full[k][i];
    for (std::size_t g = 0; g < groups.size(); ++g) {
      double worst = 0.0;
      for (int k = 0; k < o.states; ++k) {
        const double share = (rb.full[k][i] - rb.without_group[g][k][i]) - (ra.full[k][i] - ra.without_group[g][k][i]);
        worst = std::max(worst, std::fabs(share));
        rest[k] -= share;
      }
      shares.push_back({groups[g], worst / norm});
    }
    double worst_rest = 0.0;
    for (double x : rest) worst_rest = std::max(worst_rest, std::fabs(x));
    shares.push_back({"inertia_and_velocity_terms", worst_rest / norm});
    std::stable_sort(shares.begin(), shares.end(), [](const auto& x, const auto& y) { return x.rel_diff > y.rel_diff; });
    for (std::size_t s = 0; s < shares.size() && s < 3; ++s)
      if (shares[s].rel_diff > 0.0) d.top_elements.push_back(shares[s]);
    res.max_rel_diff = std::max(res.max_rel_diff, d.rel_diff);
    res.per_dof.push_back(d);
  }
  return res;
}

nlohmann::json auditJson(const AuditResult& r) {
  nlohmann::json dofs = nlohmann::json::array();
  for (const auto& d : r.per_dof) {
    nlohmann::json top = nlohmann::json::array();
    for (const auto& s : d.top_elements) top.push_back({{"group", s.group}, {"rel_diff", s.rel_diff}});
    dofs.push_back({{"dof", d.dof}, {"rel_diff", d.rel_diff}, {"scale", d.scale}, {"top_elements", top}});
  }
  return {{"max_rel_diff", r.max_rel_diff},
          {"per_dof", dofs},
          {"reference", r.reference},
          {"other", r.other},
          {"states", r.options.states},
          {"amplitude", r.options.amplitude},
          {"seed", r.options.seed},
          {"first_order", r.options.first_order},
          {"reference_static_accel", r.reference_static_accel},
          {"other_static_accel", r.other_static_accel}};
}

std::string formatAuditTable(const AuditResult& r) {
  std::ostringstream out;
  char line[512];
  out << r.other << " against " << r.reference << ": accelerations at " << r.options.states
      << " random states, amplitude " << r.options.amplitude << " (seed " << r.options.seed << ")"
      << (r.options.first_order ? ", first-order part" : "") << "\n";
  std::snprintf(line, sizeof line, "%-22s %10s %11s  %s\n", "dof", "rel diff", "scale", "largest shares (group: rel diff)");
  out << line;
  for (const auto& d : r.per_dof) {
    std::string top;
    for (const auto& s : d.top_elements) {
      char b[96];
      std::snprintf(b, sizeof b, "%s%s %.3g", top.empty() ? "" : ", ", s.group.c_str(), s.rel_diff);
      top += b;
    }
    std::snprintf(line, sizeof line, "%-22s %10.3g %11.3g  %s\n", d.dof.c_str(), d.rel_diff, d.scale, top.c_str());
    out << line;
  }
  std::snprintf(line, sizeof line, "max rel diff %.3g; |qdd| at the static equilibria: %s %.2g, %s %.2g\n",
                r.max_rel_diff, r.reference.c_str(), r.reference_static_accel, r.other.c_str(), r.other_static_accel);
  out << line;
  return out.str();
}

}  // namespace railcar::analysis
