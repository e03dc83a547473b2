#pragma once
// The compiled engine's mass matrix and generalized forces, by blocks, over the generated
// Jacobians' structural non-zeros (docs/compiled.md "Cost per evaluation"):
//   M = sum_b m_b Jv_b^T Jv_b + Jw_b^T I_b Jw_b,   Q = sum_b Jv_b^T fv_b + Jw_b^T fw_b,
// each product over the entries of Jv, Jw that the generator found not identically zero
// (generated::kJvNonZero, kJwNonZero: e.g. a truck's CG moves with x and z only, its angular
// velocity depends on its three angle rates only), unrolled at compile time per body.
// M is block diagonal (checked at compile time from the same tables): the car body with both
// bolsters (14 x 14), each truck's angles (3 x 3), the rest single masses. The 14 x 14 block
// is ordered front bolster's own z, psi, phi, alpha, rear bolster's own, then the car body's
// six: the two bolsters do not couple, so that zero block stays zero in the Cholesky factor
// (no fill-in: an envelope factorization, about 2/3 of the dense one's work).
#include <cmath>
#include <utility>

#include "compiled/generated/BodyKinematics.h"
#include "core/PaperCoordinates.h"

namespace railcar::compiled::blocks {

namespace gen = generated;
constexpr int kN = gen::kNumCoordinates;
constexpr int kC = gen::kMaxBodyCoordinates;
constexpr int kCoupledSize = 14;   // car body and bolsters: paper q1..q14

/// Block of paper coordinate i: 0 car body and bolsters, 1 front truck's angles, 2 rear's, 3 a single mass.
constexpr int blockOf(int i) {
  return i < kCoupledSize ? 0 : (i >= paper::PSI4 && i <= paper::ALPHA4) ? 1 : (i >= paper::PSI5 && i <= paper::ALPHA5) ? 2 : 3;
}
/// Position of i in its block (singles: the paper index).
constexpr int positionOf(int i) {
  return i < 6 ? 8 + i : i < kCoupledSize ? i - 6 : blockOf(i) == 1 ? i - paper::PSI4 : blockOf(i) == 2 ? i - paper::PSI5 : i;
}
/// The coupled block's structural zeros: front bolster's own coordinates against the rear's.
constexpr bool coupledZero(int a, int b) { return (a < 4 && b >= 4 && b < 8) || (b < 4 && a >= 4 && a < 8); }
/// Its envelope: the first column of row i that is not a structural zero.
constexpr int firstCoupled(int i) { return i >= 4 && i < 8 ? 4 : 0; }

constexpr bool anyV(int b, int c) { return gen::kJvNonZero[b][c] || gen::kJvNonZero[b][kC + c] || gen::kJvNonZero[b][2 * kC + c]; }
constexpr bool anyW(int b, int c) { return gen::kJwNonZero[b][c] || gen::kJwNonZero[b][kC + c] || gen::kJwNonZero[b][2 * kC + c]; }
/// Entry (ci, cj) of body b's part of M is not identically zero.
constexpr bool couples(int b, int ci, int cj) {
  bool v = false;
  for (int r = 0; r < 3; ++r) v = v || (gen::kJvNonZero[b][r * kC + ci] && gen::kJvNonZero[b][r * kC + cj]);
  return v || (anyW(b, ci) && anyW(b, cj));
}
/// Every non-zero of M lies in one block, and none in the coupled block's zero part.
constexpr bool blockDiagonal() {
  for (int b = 0; b < gen::kNumBodies; ++b)
    for (int ci = 0; ci < gen::kBodyNumCoordinates[b]; ++ci)
      for (int cj = 0; cj < gen::kBodyNumCoordinates[b]; ++cj) {
        if (!couples(b, ci, cj)) continue;
        const int i = gen::kBodyCoordinates[b][ci], j = gen::kBodyCoordinates[b][cj];
        if (blockOf(i) != blockOf(j) || (blockOf(i) == 3 && i != j)) return false;
        if (blockOf(i) == 0 && coupledZero(positionOf(i), positionOf(j))) return false;
      }
  return true;
}
static_assert(blockDiagonal(), "the generated Jacobians couple coordinates across the mass matrix's blocks");

/// M's blocks (lower triangles, A[column][row] with row >= column, in block positions) and Q.
struct MassBlocks {
  double A[kCoupledSize][kCoupledSize];
  double T[2][3][3];
  double d[kN];   // single masses, at their paper index
  double Q[kN];   // paper order
  void clear() {
    for (auto& c : A)
      for (double& x : c) x = 0.0;
    for (auto& t : T)
      for (auto& c : t)
        for (double& x : c) x = 0.0;
    for (int i = 0; i < kN; ++i) d[i] = Q[i] = 0.0;
  }
  template <int I, int J>
  void add(double m) {   // M(I, J) += m, I and J paper indices of one block
    constexpr int bi = blockOf(I), pi = positionOf(I), pj = positionOf(J);
    constexpr int lo = pi < pj ? pi : pj, hi = pi < pj ? pj : pi;
    if constexpr (bi == 0) A[lo][hi] += m;
    else if constexpr (bi == 3) d[I] += m;
    else T[bi - 1][lo][hi] += m;
  }
};

/// Body B's part: m Jv^T Jv + Jw^T I Jw over its coordinates (lower triangle) and Jv^T fv + Jw^T fw.
template <int B>
struct BodyProjection {
  static constexpr int NB = gen::kBodyNumCoordinates[B];
  const double* Jv;
  const double* Jw;
  double mass;
  double I[3][3];   // inertia about the CG, ground frame
  double fv[3], fw[3];
  double IJw[3][kC];   // I Jw, the columns Jw has

  template <int R, int C>
  static constexpr bool nzv() { return gen::kJvNonZero[B][R * kC + C]; }
  template <int R, int C>
  static constexpr bool nzw() { return gen::kJwNonZero[B][R * kC + C]; }

  template <int C>
  void inertiaColumn() {
    if constexpr (anyW(B, C))
      for (int r = 0; r < 3; ++r) {
        double s = 0.0;
        if constexpr (nzw<0, C>()) s += I[r][0] * Jw[C];
        if constexpr (nzw<1, C>()) s += I[r][1] * Jw[kC + C];
        if constexpr (nzw<2, C>()) s += I[r][2] * Jw[2 * kC + C];
        IJw[r][C] = s;
      }
  }
  template <int Ci, int Cj>
  void entry(MassBlocks& M) const {
    if constexpr (Cj <= Ci && couples(B, Ci, Cj)) {
      double v = 0.0, w = 0.0;
      if constexpr (nzv<0, Ci>() && nzv<0, Cj>()) v += Jv[Ci] * Jv[Cj];
      if constexpr (nzv<1, Ci>() && nzv<1, Cj>()) v += Jv[kC + Ci] * Jv[kC + Cj];
      if constexpr (nzv<2, Ci>() && nzv<2, Cj>()) v += Jv[2 * kC + Ci] * Jv[2 * kC + Cj];
      if constexpr (anyW(B, Ci) && anyW(B, Cj)) {
        if constexpr (nzw<0, Ci>()) w += Jw[Ci] * IJw[0][Cj];
        if constexpr (nzw<1, Ci>()) w += Jw[kC + Ci] * IJw[1][Cj];
        if constexpr (nzw<2, Ci>()) w += Jw[2 * kC + Ci] * IJw[2][Cj];
      }
      M.template add<gen::kBodyCoordinates[B][Ci], gen::kBodyCoordinates[B][Cj]>(mass * v + w);
    }
  }
  template <int Ci>
  void force(MassBlocks& M) const {
    double v = 0.0, w = 0.0;
    if constexpr (nzv<0, Ci>()) v += Jv[Ci] * fv[0];
    if constexpr (nzv<1, Ci>()) v += Jv[kC + Ci] * fv[1];
    if constexpr (nzv<2, Ci>()) v += Jv[2 * kC + Ci] * fv[2];
    if constexpr (nzw<0, Ci>()) w += Jw[Ci] * fw[0];
    if constexpr (nzw<1, Ci>()) w += Jw[kC + Ci] * fw[1];
    if constexpr (nzw<2, Ci>()) w += Jw[2 * kC + Ci] * fw[2];
    M.Q[gen::kBodyCoordinates[B][Ci]] += v + w;
  }
  template <int Ci, std::size_t... Cj>
  void row(MassBlocks& M, std::index_sequence<Cj...>) const {
    force<Ci>(M);
    (entry<Ci, static_cast<int>(Cj)>(M), ...);
  }
  template <std::size_t... Ci>
  void all(MassBlocks& M, std::index_sequence<Ci...> cs) {
    (inertiaColumn<static_cast<int>(Ci)>(), ...);
    (row<static_cast<int>(Ci)>(M, cs), ...);
  }
  void addTo(MassBlocks& M) { all(M, std::make_index_sequence<NB>{}); }
};

template <int B, bool Angular, int C>
void jacobianColumnTimes(const double* J, const double* u, double (&out)[3]) {
  constexpr const bool* nz = Angular ? gen::kJwNonZero[B] : gen::kJvNonZero[B];
  const double uc = u[gen::kBodyCoordinates[B][C]];
  if constexpr (nz[C]) out[0] += J[C] * uc;
  if constexpr (nz[kC + C]) out[1] += J[kC + C] * uc;
  if constexpr (nz[2 * kC + C]) out[2] += J[2 * kC + C] * uc;
}
template <int B, bool Angular, std::size_t... C>
void jacobianTimes(const double* J, const double* u, double (&out)[3], std::index_sequence<C...>) {
  (jacobianColumnTimes<B, Angular, static_cast<int>(C)>(J, u, out), ...);
}
/// out += J u over body B's coordinates, J = kin.Jv (Angular false) or kin.Jw, u in paper order
/// (the body's velocity from qd, its acceleration from qdd), over the structural non-zeros only (the
/// others are not written by generated::bodyKinematics).
template <int B, bool Angular>
void jacobianTimes(const double* J, const double* u, double (&out)[3]) {
  jacobianTimes<B, Angular>(J, u, out, std::make_index_sequence<gen::kBodyNumCoordinates[B]>{});
}

/// y = A^-1 y for one symmetric positive definite block (lower triangle A[column][row]): Cholesky
/// A = L L^T over the envelope, row i's entries from column first(i) on (those left of it are
/// zero and stay zero in L), fixed size. False if not positive definite.
template <int N, typename First>
bool choleskySolve(double (&A)[N][N], double (&y)[N], First first) {
  // left-looking by rows: L(i, j) = (A(i, j) - sum_k L(i, k) L(j, k)) / L(j, j), k over both envelopes
  double inv_diag[N];
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) {
    const int fi = first(i);
#pragma GCC unroll 16
    for (int j = fi; j < i; ++j) {
      const int k0 = fi > first(j) ? fi : first(j);
      double s = A[j][i];
#pragma GCC unroll 16
      for (int k = k0; k < j; ++k) s -= A[k][i] * A[k][j];
      A[j][i] = s * inv_diag[j];
    }
    double s = A[i][i];
#pragma GCC unroll 16
    for (int k = fi; k < i; ++k) s -= A[k][i] * A[k][i];
    if (!(s > 0.0)) return false;
    inv_diag[i] = 1.0 / std::sqrt(s);
  }
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) {   // L z = y
    double s = y[i];
#pragma GCC unroll 16
    for (int k = first(i); k < i; ++k) s -= A[k][i] * y[k];
    y[i] = s * inv_diag[i];
  }
#pragma GCC unroll 16
  for (int j = N - 1; j >= 0; --j) {   // L^T x = z
    y[j] *= inv_diag[j];
#pragma GCC unroll 16
    for (int i = first(j); i < j; ++i) y[i] -= A[i][j] * y[j];
  }
  return true;
}

/// qdd = M^-1 Q by blocks (M's blocks are overwritten). False if a block is not positive definite.
inline bool solve(MassBlocks& M, double* qdd) {
  double y[kCoupledSize];
  for (int i = 0; i < kCoupledSize; ++i) y[positionOf(i)] = M.Q[i];
  if (!choleskySolve<kCoupledSize>(M.A, y, [](int i) { return firstCoupled(i); })) return false;
  for (int i = 0; i < kCoupledSize; ++i) qdd[i] = y[positionOf(i)];
  for (int t = 0; t < 2; ++t) {
    const int base = t == 0 ? paper::PSI4 : paper::PSI5;
    double z[3] = {M.Q[base], M.Q[base + 1], M.Q[base + 2]};
    if (!choleskySolve<3>(M.T[t], z, [](int) { return 0; })) return false;
    for (int i = 0; i < 3; ++i) qdd[base + i] = z[i];
  }
  for (int i = 0; i < kN; ++i)
    if (blockOf(i) == 3) {
      if (!(M.d[i] > 0.0)) return false;
      qdd[i] = M.Q[i] / M.d[i];
    }
  return true;
}

}  // namespace railcar::compiled::blocks
