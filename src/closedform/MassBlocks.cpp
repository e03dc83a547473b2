#include "closedform/MassBlocks.h"

#include <numeric>

#include <Eigen/Cholesky>


namespace railcar::closedform {

MassBlocks::MassBlocks() : index_(kN), start_{0, kN} { std::iota(index_.begin(), index_.end(), 0); }

MassBlocks::MassBlocks(const std::array<bool, kN * kN>& nonzero) {
  std::array<int, kN> component;
  component.fill(-1);
  int n_components = 0;
  for (int seed = 0; seed < kN; ++seed) {   // depth-first search of the pattern's graph
    if (component[seed] >= 0) continue;
    std::vector<int> stack{seed};
    component[seed] = n_components;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      for (int j = 0; j < kN; ++j)
        if (component[j] < 0 && (nonzero[i * kN + j] || nonzero[j * kN + i])) {
          component[j] = n_components;
          stack.push_back(j);
        }
    }
    ++n_components;
  }
  start_.push_back(0);
  for (int c = 0; c < n_components; ++c) {
    for (int i = 0; i < kN; ++i)
      if (component[i] == c) index_.push_back(i);
    start_.push_back(static_cast<int>(index_.size()));
  }
}

std::vector<int> MassBlocks::block(int k) const {
  return std::vector<int>(index_.begin() + start_[k], index_.begin() + start_[k + 1]);
}

MassBlocks::Vector MassBlocks::solve(const Matrix& M, const Vector& r) const {
  using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kN, kN>;   // no heap
  using BlockVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kN, 1>;
  Vector x;
  for (int k = 0; k + 1 < static_cast<int>(start_.size()); ++k) {
    const int* idx = index_.data() + start_[k];
    const int n = start_[k + 1] - start_[k];
    if (n == 1) {   // a single mass or inertia
      x[idx[0]] = r[idx[0]] / M(idx[0], idx[0]);
      continue;
    }
    Block A(n, n);
    BlockVector b(n);
    for (int i = 0; i < n; ++i) {
      b[i] = r[idx[i]];
      for (int j = 0; j < n; ++j) A(i, j) = M(idx[i], idx[j]);
    }
    const Eigen::LLT<Block> llt(A);
    // a block that is not positive definite (bad inertia data): the pivoted LDLT of the dense
    // solve before, whose non-finite or wild result the static equilibrium and the run guards report
    const BlockVector xb = llt.info() == Eigen::Success ? BlockVector(llt.solve(b)) : BlockVector(A.ldlt().solve(b));
    for (int i = 0; i < n; ++i) x[idx[i]] = xb[i];
  }
  return x;
}

}  // namespace railcar::closedform
