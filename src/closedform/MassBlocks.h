#pragma once
// The closed-form mass matrix M(q) solved block by block (issue 16). M of the paper's energies is
// block diagonal by body (51 of 729 entries non-zero: the car body's lateral, roll and yaw
// couple, each bolster's and truck's three angles couple, the rest are single masses), so
// M qdd = r splits into independent solves of at most 4 unknowns instead of one 27x27
// factorization; the corrected variant's second-order terms couple the car body and the
// bolsters into one 14x14 block and leave the rest as they are. The blocks are the connected
// components of M's pattern (the generator finds them from the symbolic M and writes M block by
// block, "packed": each block's entries row-major, one block after the other, nothing outside
// them). Blocks of up to 4 coordinates (all of the paper variant's) are solved with Eigen's
// unrolled fixed-size inverse; a larger one is symmetric positive definite for physical data (a
// kinetic energy) and solved by Cholesky. No allocation.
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
  /// A layout given as tables (the generated one, generated::Equations): block k holds the
  /// coordinates coordinates[start[k] .. start[k + 1]).
  MassBlocks(int num_blocks, const int* start, const int* coordinates);

  int numBlocks() const { return static_cast<int>(start_.size()) - 1; }
  /// The coordinates of block k, ascending.
  std::vector<int> block(int k) const;

  /// M block by block (the generated massMatrix's layout): at most kN * kN values.
  using Packed = std::array<double, kN * kN>;
  /// The packed blocks of a dense M (entries outside the blocks are dropped), and back (zeros there).
  void pack(const Matrix& M, double* packed) const;
  Matrix unpack(const double* packed) const;

  /// x with M x = r, M given packed: a division for a single coordinate, the fixed-size inverse
  /// for blocks of 2 to 4, Cholesky for a larger block or the pivoted LDLT if it is not positive
  /// definite (bad data; what the dense solve did); inf or NaN for a singular block (a zero mass,
  /// as before: the callers' finiteness checks report it).
  Vector solve(const double* packed, const Vector& r) const;
  /// The same for a dense symmetric M with this pattern (entries outside the blocks are ignored).
  Vector solve(const Matrix& M, const Vector& r) const;
  /// v^T M v, M packed (twice the kinetic energy for v = qd).
  double quadraticForm(const double* packed, const Vector& v) const;

 private:
  void setOffsets();
  std::vector<int> index_;    // the coordinates of block k: index_[start_[k] .. start_[k + 1])
  std::vector<int> start_;
  std::vector<int> offset_;   // where block k starts in the packed values
  // the blocks of one coordinate (their coordinate and packed value), then the others' indices:
  // the solve and the quadratic form take the single ones in one tight loop
  std::vector<int> single_coordinate_, single_offset_, coupled_blocks_;
};

}  // namespace railcar::closedform
