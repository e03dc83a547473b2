#include "closedform/MassBlocks.h"

#include <array>
#include <numeric>

#include <Eigen/Cholesky>
#include <Eigen/LU>   // fixed-size inverse


namespace railcar::closedform {

namespace {

/// x = A^-1 b for one block of N = 2..4 coordinates: Eigen's unrolled fixed-size inverse
/// (cofactors), cheaper than a factorization at this size; regular indefinite blocks (bad data)
/// get their exact solution as from the pivoted LDLT, singular ones inf or NaN.
template <int N>
void solveSmallBlock(const double* packed, const int* idx, const MassBlocks::Vector& r, MassBlocks::Vector& x) {
  using Block = Eigen::Matrix<double, N, N>;
  using BlockVector = Eigen::Matrix<double, N, 1>;
  // the packed block is row-major; a symmetric block reads the same column-major
  const Block Ainv = Eigen::Map<const Block>(packed).inverse();
  BlockVector b;
  for (int i = 0; i < N; ++i) b[i] = r[idx[i]];
  const BlockVector xb = Ainv * b;
  for (int i = 0; i < N; ++i) x[idx[i]] = xb[i];
}

/// The same for a symmetric 3x3 block by its cofactors (Cramer's rule, as Eigen's 3x3 inverse,
/// without writing the inverse to memory and reading it back): one division; exact for a regular
/// indefinite block too, inf or NaN for a singular one.
void solveSymmetric3(const double* a, const int* idx, const MassBlocks::Vector& r, MassBlocks::Vector& x) {
  const double a00 = a[0], a01 = a[1], a02 = a[2], a11 = a[4], a12 = a[5], a22 = a[8];
  const double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
  const double c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
  const double inv_det = 1.0 / (a00 * c00 + a01 * c01 + a02 * c02);
  const double b0 = r[idx[0]], b1 = r[idx[1]], b2 = r[idx[2]];
  x[idx[0]] = (c00 * b0 + c01 * b1 + c02 * b2) * inv_det;
  x[idx[1]] = (c01 * b0 + c11 * b1 + c12 * b2) * inv_det;
  x[idx[2]] = (c02 * b0 + c12 * b1 + c22 * b2) * inv_det;
}

/// x = A^-1 b for one larger symmetric block (the corrected variant's 14x14): Cholesky, or the
/// pivoted LDLT for a block that is not positive definite.
void solveBlock(int n, const double* packed, const int* idx, const MassBlocks::Vector& r, MassBlocks::Vector& x) {
  using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MassBlocks::kN, MassBlocks::kN>;   // no heap
  using BlockVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MassBlocks::kN, 1>;
  // the packed block is row-major; a symmetric block reads the same column-major
  const Block A = Eigen::Map<const Block>(packed, n, n);
  BlockVector b(n);
  for (int i = 0; i < n; ++i) b[i] = r[idx[i]];
  const Eigen::LLT<Block> llt(A);
  const BlockVector xb = llt.info() == Eigen::Success ? BlockVector(llt.solve(b)) : BlockVector(A.ldlt().solve(b));
  for (int i = 0; i < n; ++i) x[idx[i]] = xb[i];
}

}  // namespace

MassBlocks::MassBlocks() : index_(kN), start_{0, kN} {
  std::iota(index_.begin(), index_.end(), 0);
  setOffsets();
}

MassBlocks::MassBlocks(int num_blocks, const int* start, const int* coordinates)
    : index_(coordinates, coordinates + start[num_blocks]), start_(start, start + num_blocks + 1) {
  setOffsets();
}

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
  setOffsets();
}

void MassBlocks::setOffsets() {
  offset_.assign(1, 0);
  single_coordinate_.clear();
  single_offset_.clear();
  coupled_blocks_.clear();
  for (int k = 0; k < numBlocks(); ++k) {
    const int n = start_[k + 1] - start_[k];
    if (n == 1) {
      single_coordinate_.push_back(index_[start_[k]]);
      single_offset_.push_back(offset_.back());
    } else {
      coupled_blocks_.push_back(k);
    }
    offset_.push_back(offset_.back() + n * n);
  }
}

std::vector<int> MassBlocks::block(int k) const {
  return std::vector<int>(index_.begin() + start_[k], index_.begin() + start_[k + 1]);
}

void MassBlocks::pack(const Matrix& M, double* packed) const {
  for (int k = 0; k < numBlocks(); ++k) {
    const int* idx = index_.data() + start_[k];
    const int n = start_[k + 1] - start_[k];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) packed[offset_[k] + i * n + j] = M(idx[i], idx[j]);
  }
}

MassBlocks::Matrix MassBlocks::unpack(const double* packed) const {
  Matrix M = Matrix::Zero();
  for (int k = 0; k < numBlocks(); ++k) {
    const int* idx = index_.data() + start_[k];
    const int n = start_[k + 1] - start_[k];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M(idx[i], idx[j]) = packed[offset_[k] + i * n + j];
  }
  return M;
}

MassBlocks::Vector MassBlocks::solve(const double* packed, const Vector& r) const {
  Vector x;
  // the single masses and inertias: gathered, divided in one vectorized loop, scattered
  const int ns = static_cast<int>(single_coordinate_.size());
  std::array<double, kN> num, den;
  for (int s = 0; s < ns; ++s) {
    num[s] = r[single_coordinate_[s]];
    den[s] = packed[single_offset_[s]];
  }
  for (int s = 0; s < ns; ++s) num[s] /= den[s];
  for (int s = 0; s < ns; ++s) x[single_coordinate_[s]] = num[s];
  for (const int k : coupled_blocks_) {
    const int* idx = index_.data() + start_[k];
    const int n = start_[k + 1] - start_[k];
    const double* a = packed + offset_[k];
    switch (n) {
      case 2: solveSmallBlock<2>(a, idx, r, x); break;
      case 3: solveSymmetric3(a, idx, r, x); break;
      case 4: solveSmallBlock<4>(a, idx, r, x); break;
      default: solveBlock(n, a, idx, r, x); break;
    }
  }
  return x;
}

MassBlocks::Vector MassBlocks::solve(const Matrix& M, const Vector& r) const {
  Packed packed;
  pack(M, packed.data());
  return solve(packed.data(), r);
}

namespace {

/// v_b^T A v_b for one block of N coordinates (fixed size: unrolled).
template <int N>
double blockQuadraticForm(const double* a, const int* idx, const MassBlocks::Vector& v) {
  double vb[N];
  for (int i = 0; i < N; ++i) vb[i] = v[idx[i]];
  double sum = 0.0;
  for (int i = 0; i < N; ++i) {
    double row = 0.0;
    for (int j = 0; j < N; ++j) row += a[i * N + j] * vb[j];
    sum += vb[i] * row;
  }
  return sum;
}

}  // namespace

double MassBlocks::quadraticForm(const double* packed, const Vector& v) const {
  double sum = 0.0;
  for (std::size_t s = 0; s < single_coordinate_.size(); ++s) {
    const double vi = v[single_coordinate_[s]];
    sum += vi * (packed[single_offset_[s]] * vi);
  }
  for (const int k : coupled_blocks_) {
    const int* idx = index_.data() + start_[k];
    const int n = start_[k + 1] - start_[k];
    const double* a = packed + offset_[k];
    switch (n) {
      case 2: sum += blockQuadraticForm<2>(a, idx, v); break;
      case 3: sum += blockQuadraticForm<3>(a, idx, v); break;
      case 4: sum += blockQuadraticForm<4>(a, idx, v); break;
      default:
        for (int i = 0; i < n; ++i) {
          double row = 0.0;
          for (int j = 0; j < n; ++j) row += a[i * n + j] * v[idx[j]];
          sum += v[idx[i]] * row;
        }
    }
  }
  return sum;
}

}  // namespace railcar::closedform
