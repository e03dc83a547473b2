#include "solver/StaticEquilibrium.h"

#include <Eigen/QR>

#include "core/Error.h"
#include "core/NumberText.h"

namespace railcar::solver {

Eigen::VectorXd solveStaticEquilibrium(const Residual& residual, int n, double tolerance_lb,
                                       const std::string& who) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd r = residual(q);
  for (int iter = 0; iter < 60 && r.lpNorm<Eigen::Infinity>() >= tolerance_lb; ++iter) {
    Eigen::MatrixXd K(n, n);
    for (int j = 0; j < n; ++j) {
      const double h = 1e-7;   // in or rad: central differences, error O(h^2) of a smooth Q
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      K.col(j) = (residual(qp) - residual(qm)) / (2 * h);
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(K);
    cod.setThreshold(1e-12);
    const Eigen::VectorXd step = cod.solve(-r);
    double lambda = 1.0;
    Eigen::VectorXd q_new = q + step, r_new = residual(q_new);
    while (r_new.norm() > r.norm() && lambda > 1e-3) {
      lambda *= 0.5;
      q_new = q + lambda * step;
      r_new = residual(q_new);
    }
    q = q_new;
    r = r_new;
  }
  if (r.lpNorm<Eigen::Infinity>() < tolerance_lb) return q;
  throw Error(who + ": static equilibrium did not converge (residual " +
              roundTripText(r.lpNorm<Eigen::Infinity>()) + " lb)");
}

}  // namespace railcar::solver
