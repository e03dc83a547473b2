#pragma once
// The closed-form mass matrix M(q) solved block by block (issue 16). M of the paper's energies is
// block diagonal by body (51 of 729 entries non-zero: the car body's lateral, roll and yaw
// couple, each bolster's and truck's three angles couple, the rest are single masses), so
// M qdd = r splits into independent solves of at most 4 unknowns instead of one 27x27
// factorization; the corrected variant's second-order terms couple the car body and the
// bolsters into one 14x14 block and leave the rest as they are. The blocks are the connected
// components of M's pattern (ClosedFormModel finds it once from the generated M). Each block is
// symmetric positive definite for physical data (a kinetic energy), so each solve is a Cholesky
// factorization.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "closedform/generated/PaperEquations.h"

namespace railcar::closedform {

class MassBlocks {
 public:
  static constexpr int kN = generated::kNumCoordinates;
  using Matrix = Eigen::Matrix<double, kN, kN, Eigen::RowMajor>;
  using Vector = Eigen::Matrix<double, kN, 1>;

  /// One block of all coordinates (a dense solve).
  MassBlocks();
  /// The connected components of `nonzero` (row-major kN x kN; symmetric).
  explicit MassBlocks(const std::array<bool, kN * kN>& nonzero);

  int numBlocks() const { return static_cast<int>(start_.size()) - 1; }
  /// The coordinates of block k, ascending.
  std::vector<int> block(int k) const;

  /// x with M x = r, M symmetric with this pattern (entries outside the blocks are ignored):
  /// Cholesky per block, the pivoted LDLT for a block that is not positive definite (bad data;
  /// what the dense solve did), a division for a single coordinate (inf or NaN for a zero mass,
  /// as before: the callers' finiteness checks report it).
  Vector solve(const Matrix& M, const Vector& r) const;

 private:
  std::vector<int> index_;   // the coordinates of block k: index_[start_[k] .. start_[k + 1])
  std::vector<int> start_;
};

}  // namespace railcar::closedform
