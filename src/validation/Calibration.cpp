#include "validation/Calibration.h"

#include <cmath>
#include <cstdio>
#include <atomic>
#include <mutex>
#include <sstream>

#include <ceres/ceres.h>

#include "core/Error.h"
#include "core/InputSpelling.h"
#include "scenario/ScenarioLoader.h"
#include "validation/Parallel.h"

namespace railcar::validation {

namespace {

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

struct Fitted {
  std::size_t case_index, quantity_index;
};

/// The model as Ceres sees it: parameters -> weighted residuals of the fitted quantities.
class ModelResiduals : public ceres::CostFunction {
 public:
  ModelResiduals(const std::vector<Case>& cases, const ParameterSpace& space, const std::vector<std::string>& keys,
                 const std::vector<CalibrationParameter>& bounds, const std::vector<Fitted>& fitted,
                 const CalibrationOptions& options)
      : cases_(cases), space_(space), keys_(keys), bounds_(bounds), fitted_(fitted), options_(options) {
    set_num_residuals(static_cast<int>(fitted.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(keys.size()));
  }

  /// The quantities of every case at `p` (nullopt where a run produced none).
  std::vector<std::vector<std::optional<double>>> values(const std::vector<Eigen::VectorXd>& points) const {
    const std::size_t nc = cases_.size();
    std::vector<std::vector<std::optional<double>>> flat(points.size() * nc);
    parallelFor(points.size() * nc, options_.jobs, [&](std::size_t k) {
      EvaluationSettings s = options_.evaluation;
      s.jobs = 1;
      s.artifacts.clear();
      for (std::size_t j = 0; j < keys_.size(); ++j) s.overrides[keys_[j]] = scalarText(points[k / nc][j]);
      flat[k] = evaluateCase(cases_[k % nc], space_, s).values;
    });
    evaluations_ += static_cast<int>(points.size());
    // per point, the quantities in fitted order
    std::vector<std::vector<std::optional<double>>> out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      for (const auto& f : fitted_) out[i].push_back(flat[i * nc + f.case_index][f.quantity_index]);
    return out;
  }

  bool residualsOf(const std::vector<std::optional<double>>& v, double* r) const {
    for (std::size_t i = 0; i < fitted_.size(); ++i) {
      if (!v[i]) return false;
      const Quantity& q = cases_[fitted_[i].case_index].quantities[fitted_[i].quantity_index];
      r[i] = (*v[i] - q.paper) / q.data_uncertainty;
    }
    return true;
  }

  double step(std::size_t j, double p) const {
    double scale = std::max(std::fabs(p), 1e-12);
    if (bounds_[j].lower && bounds_[j].upper) scale = std::max(scale, 1e-3 * (*bounds_[j].upper - *bounds_[j].lower));
    if (scale == 1e-12) scale = 1.0;
    return options_.relative_step * scale;
  }

  /// Weighted Jacobian by central differences (one-sided at a bound); false if a run fails.
  bool jacobian(const Eigen::VectorXd& p, Eigen::MatrixXd& J, std::vector<double>* center = nullptr) const {
    const std::size_t n = keys_.size();
    std::vector<Eigen::VectorXd> points{p};
    std::vector<double> h(n);
    for (std::size_t j = 0; j < n; ++j) {
      h[j] = step(j, p[j]);
      Eigen::VectorXd a = p, b = p;
      a[j] = bounds_[j].upper ? std::min(p[j] + h[j], *bounds_[j].upper) : p[j] + h[j];
      b[j] = bounds_[j].lower ? std::max(p[j] - h[j], *bounds_[j].lower) : p[j] - h[j];
      points.push_back(a);
      points.push_back(b);
    }
    std::vector<std::vector<std::optional<double>>> v;
    try {
      v = values(points);
    } catch (const Error&) {
      return false;
    }
    const std::size_t m = fitted_.size();
    std::vector<double> r0(m), ra(m), rb(m);
    if (!residualsOf(v[0], r0.data())) return false;
    J.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
    for (std::size_t j = 0; j < n; ++j) {
      if (!residualsOf(v[1 + 2 * j], ra.data()) || !residualsOf(v[2 + 2 * j], rb.data())) return false;
      const double span = points[1 + 2 * j][j] - points[2 + 2 * j][j];
      for (std::size_t i = 0; i < m; ++i) J(i, j) = (ra[i] - rb[i]) / span;
    }
    if (center) *center = r0;
    return true;
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const std::size_t n = keys_.size();
    Eigen::VectorXd p(static_cast<Eigen::Index>(n));
    for (std::size_t j = 0; j < n; ++j) p[j] = parameters[0][j];
    if (jacobians && jacobians[0]) {
      Eigen::MatrixXd J;
      std::vector<double> r0;
      if (!jacobian(p, J, &r0)) return false;
      for (std::size_t i = 0; i < r0.size(); ++i) {
        residuals[i] = r0[i];
        for (std::size_t j = 0; j < n; ++j) jacobians[0][i * n + j] = J(i, j);   // row-major
      }
      return true;
    }
    std::vector<std::vector<std::optional<double>>> v;
    try {
      v = values({p});
    } catch (const Error&) {
      return false;
    }
    return residualsOf(v[0], residuals);
  }

  int evaluations() const { return evaluations_; }

 private:
  const std::vector<Case>& cases_;
  const ParameterSpace& space_;
  const std::vector<std::string>& keys_;
  const std::vector<CalibrationParameter>& bounds_;
  const std::vector<Fitted>& fitted_;
  const CalibrationOptions& options_;
  mutable std::atomic<int> evaluations_{0};
};

class ProgressCallback : public ceres::IterationCallback {
 public:
  explicit ProgressCallback(const Progress& p) : progress_(p) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (progress_)
      progress_("iteration " + std::to_string(s.iteration) + ": sum r^2 = " + fmt(2.0 * s.cost) +
                (s.step_is_successful ? "" : " (step rejected)"));
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const Progress& progress_;
};

}  // namespace

CalibrationResult calibrate(const std::vector<Case>& cases, const ParameterSpace& space,
                            const std::vector<CalibrationParameter>& parameters, const CalibrationOptions& options,
                            const Progress& progress) {
  if (parameters.empty()) throw ArgumentError("params", "expected at least one KEY");
  if (cases.empty()) throw ArgumentError("case", "expected at least one validation case file");
  CalibrationResult res;
  const std::size_t n = parameters.size();
  res.start.resize(static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j) {
    const auto& par = parameters[j];
    for (std::size_t k = 0; k < j; ++k)
      if (parameters[k].key == par.key) throw Error(par.key + ": given twice in " + spellInput("params"));
    auto it = options.evaluation.overrides.find(par.key);
    double start;
    if (it != options.evaluation.overrides.end()) {
      start = std::stod(it->second);
    } else if (ParameterSpace::isScenarioKey(par.key)) {
      start = space.number(par.key, resolveScenarioPath(cases.front().scenario));
      for (const auto& c : cases) {
        const double other = space.number(par.key, resolveScenarioPath(c.scenario));
        if (other != start)
          throw Error(par.key + ": differs between the cases' scenarios (" + fmt(start) + " and " + fmt(other) +
                      "); calibrate one scenario at a time");
      }
    } else {
      start = space.number(par.key);
    }
    if ((par.lower && start < *par.lower) || (par.upper && start > *par.upper))
      throw ArgumentError("bounds",
                          "[" + (par.lower ? fmt(*par.lower) : "-inf") + ", " + (par.upper ? fmt(*par.upper) : "inf") +
                              "] excludes the start value " + fmt(start),
                          par.key);
    res.start[j] = start;
    res.keys.push_back(par.key);
  }
  for (const auto& c : cases)
    if (c.quantities.empty()) throw Error(c.source_file + ": the case has no quantities to fit");
  // the start: which quantities exist there
  EvaluationSettings s0 = options.evaluation;
  s0.jobs = options.jobs;
  for (std::size_t j = 0; j < n; ++j) s0.overrides[res.keys[j]] = scalarText(res.start[j]);
  std::vector<CaseRun> before(cases.size());
  parallelFor(cases.size(), options.jobs, [&](std::size_t i) {
    EvaluationSettings s = s0;
    s.jobs = 1;
    before[i] = evaluateCase(cases[i], space, s);
  });
  std::vector<Fitted> fitted;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    std::size_t used = 0;
    for (std::size_t qi = 0; qi < cases[ci].quantities.size(); ++qi) {
      const Quantity& q = cases[ci].quantities[qi];
      res.rows.push_back({cases[ci].name, q.name, q.paper, q.data_uncertainty, before[ci].values[qi], std::nullopt});
      if (before[ci].values[qi]) {
        fitted.push_back({ci, qi});
        ++used;
      } else {
        res.excluded.push_back(cases[ci].name + "." + q.name);
      }
    }
    if (used == 0)
      throw Error(cases[ci].source_file + ": no quantities with a value at the start (every metric is absent from "
                  "the run), nothing to fit");
  }
  if (fitted.size() < n)
    throw Error("calibration: " + std::to_string(fitted.size()) + " quantities cannot determine " + std::to_string(n) +
                " parameters; add cases or drop parameters");
  // the fit
  auto* cost = new ModelResiduals(cases, space, res.keys, parameters, fitted, options);
  ceres::Problem problem;
  Eigen::VectorXd x = res.start;
  problem.AddResidualBlock(cost, nullptr, x.data());
  for (std::size_t j = 0; j < n; ++j) {
    if (parameters[j].lower) problem.SetParameterLowerBound(x.data(), static_cast<int>(j), *parameters[j].lower);
    if (parameters[j].upper) problem.SetParameterUpperBound(x.data(), static_cast<int>(j), *parameters[j].upper);
  }
  ceres::Solver::Options so;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.parameter_tolerance = 1e-8;
  so.gradient_tolerance = 1e-12;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ProgressCallback cb(progress);
  so.callbacks.push_back(&cb);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  res.iterations = static_cast<int>(summary.iterations.size()) - 1;
  res.termination = ceres::TerminationTypeToString(summary.termination_type) + std::string(": ") + summary.message;
  res.residual_before = 2.0 * summary.initial_cost;
  res.residual_after = 2.0 * summary.final_cost;
  if (summary.termination_type != ceres::CONVERGENCE)
    throw Error("calibration did not converge in " + std::to_string(res.iterations) + " iterations (sum r^2 " +
                fmt(res.residual_before) + " -> " + fmt(res.residual_after) + "; Ceres: " + summary.message +
                "); nothing written");
  res.value = x;
  // uncertainty of the identified values from the Jacobian at the solution
  Eigen::MatrixXd J;
  std::vector<double> r;
  if (!cost->jacobian(x, J, &r)) throw Error("calibration: the model cannot be run at the solution's neighbours");
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(JtJ);
  const double lmax = std::max(eig.eigenvalues().maxCoeff(), 0.0);
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  std::vector<bool> identifiable(n, true);
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(n); ++k) {
    if (eig.eigenvalues()[k] > 1e-10 * lmax && eig.eigenvalues()[k] > 0.0) {
      inv[k] = 1.0 / eig.eigenvalues()[k];
    } else {
      // a direction the data do not see: every parameter that takes part in it is not identifiable
      for (std::size_t j = 0; j < n; ++j)
        if (std::fabs(eig.eigenvectors()(static_cast<Eigen::Index>(j), k)) > 1e-3) identifiable[j] = false;
    }
  }
  const Eigen::MatrixXd cov = eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
  res.correlation.assign(n, std::vector<std::optional<double>>(n));
  for (std::size_t j = 0; j < n; ++j) {
    if (identifiable[j]) res.std_error.push_back(std::sqrt(cov(j, j)));
    else res.std_error.push_back(std::nullopt);
    for (std::size_t k = 0; k < n; ++k)
      if (identifiable[j] && identifiable[k] && cov(j, j) > 0 && cov(k, k) > 0)
        res.correlation[j][k] = cov(j, k) / std::sqrt(cov(j, j) * cov(k, k));
  }
  // the quantities at the solution
  EvaluationSettings s1 = options.evaluation;
  for (std::size_t j = 0; j < n; ++j) s1.overrides[res.keys[j]] = scalarText(x[j]);
  std::vector<CaseRun> after(cases.size());
  parallelFor(cases.size(), options.jobs, [&](std::size_t i) {
    EvaluationSettings s = s1;
    s.jobs = 1;
    after[i] = evaluateCase(cases[i], space, s);
  });
  std::size_t k = 0;
  for (std::size_t ci = 0; ci < cases.size(); ++ci)
    for (std::size_t qi = 0; qi < cases[ci].quantities.size(); ++qi) res.rows[k++].after = after[ci].values[qi];
  res.evaluations = cost->evaluations() + 2 * static_cast<int>(cases.size());
  return res;
}

namespace {
nlohmann::json numberOrNull(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json calibrationJson(const CalibrationResult& r) {
  nlohmann::json params = nlohmann::json::object();
  for (std::size_t j = 0; j < r.keys.size(); ++j)
    params[r.keys[j]] = {{"value", r.value[static_cast<Eigen::Index>(j)]}, {"std_error", numberOrNull(r.std_error[j])}};
  nlohmann::json corr = nlohmann::json::array();
  for (const auto& row : r.correlation) {
    nlohmann::json jr = nlohmann::json::array();
    for (const auto& c : row) jr.push_back(numberOrNull(c));
    corr.push_back(jr);
  }
  return {{"parameters", params}, {"residual_before", r.residual_before}, {"residual_after", r.residual_after},
          {"correlation", corr}};
}

nlohmann::json calibrationReport(const CalibrationResult& r, const std::vector<CalibrationParameter>& parameters,
                                 const std::vector<Case>& cases, const CalibrationOptions& options) {
  nlohmann::json doc = calibrationJson(r);
  for (std::size_t j = 0; j < r.keys.size(); ++j) {
    auto& p = doc["parameters"][r.keys[j]];
    p["start"] = r.start[static_cast<Eigen::Index>(j)];
    p["lower"] = numberOrNull(parameters[j].lower);
    p["upper"] = numberOrNull(parameters[j].upper);
  }
  doc["order"] = r.keys;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"case", row.case_name}, {"name", row.name}, {"paper", row.paper}, {"u_data", row.u_data},
                    {"railcar_before", numberOrNull(row.before)}, {"railcar_after", numberOrNull(row.after)}});
  doc["quantities"] = rows;
  doc["excluded"] = r.excluded;
  nlohmann::json files = nlohmann::json::array();
  for (const auto& c : cases) files.push_back(c.source_file);
  doc["cases"] = files;
  doc["engine"] = options.evaluation.engine;
  doc["iterations"] = r.iterations;
  doc["model_evaluations"] = r.evaluations;
  doc["termination"] = r.termination;
  doc["residual_definition"] = "sum over the fitted quantities of ((railcar - paper) / u_data)^2";
  doc["std_error_definition"] = "sqrt(diag((J^T J)^-1)), J the Jacobian of the weighted residuals at the solution "
                                "(central differences); null: the data do not identify the parameter";
  return doc;
}

std::string formatCalibration(const CalibrationResult& r) {
  std::ostringstream out;
  char line[512];
  out << "calibration: " << r.termination << " after " << r.iterations << " iterations, " << r.evaluations
      << " model evaluations\n";
  std::snprintf(line, sizeof line, "%-40s %14s %14s %14s\n", "parameter", "start", "value", "std error");
  out << line;
  for (std::size_t j = 0; j < r.keys.size(); ++j) {
    std::snprintf(line, sizeof line, "%-40s %14s %14s %14s\n", r.keys[j].c_str(),
                  fmt(r.start[static_cast<Eigen::Index>(j)]).c_str(), fmt(r.value[static_cast<Eigen::Index>(j)]).c_str(),
                  r.std_error[j] ? fmt(*r.std_error[j]).c_str() : "not identified");
    out << line;
  }
  if (r.keys.size() > 1) {
    out << "correlation:\n";
    for (const auto& row : r.correlation) {
      for (const auto& c : row) out << "  " << (c ? fmt(*c) : std::string("-"));
      out << "\n";
    }
  }
  out << "sum of squared weighted residuals: " << fmt(r.residual_before) << " -> " << fmt(r.residual_after) << "\n";
  std::snprintf(line, sizeof line, "%-22s %-32s %12s %12s %12s\n", "case", "quantity", "paper", "before", "after");
  out << line;
  for (const auto& row : r.rows) {
    std::snprintf(line, sizeof line, "%-22s %-32s %12s %12s %12s\n", row.case_name.c_str(), row.name.c_str(),
                  fmt(row.paper).c_str(), row.before ? fmt(*row.before).c_str() : "none",
                  row.after ? fmt(*row.after).c_str() : "none");
    out << line;
  }
  for (const auto& e : r.excluded) out << "not fitted (no value at the start): " << e << "\n";
  return out.str();
}

}  // namespace railcar::validation
