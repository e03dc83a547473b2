#pragma once
// Interface of the generated closed-form equations (tools/derive_closedform.py).
// Arrays are row-major; n = 27 coordinates in the paper's order (q1..q27).
namespace railcar::closedform::generated {

inline constexpr int kNumCoordinates = 27;
inline constexpr int kNumInputs = 17;  // V1..V8, R9..R16, ys
inline constexpr int kNumElements = 52;
inline constexpr int kNumPoints = 6;

/// Every symbol of the paper the equations use (App. A notation).
struct PaperSymbols {
  double m1;
  double m2;
  double m3;
  double m4;
  double m5;
  double m6;
  double Ix1;
  double Iy1;
  double Iz1;
  double Ix2;
  double Iy2;
  double Iz2;
  double Ix3;
  double Iy3;
  double Iz3;
  double Ix4;
  double Iy4;
  double Iz4;
  double Ix5;
  double Iy5;
  double Iz5;
  double r1;
  double r2;
  double r3;
  double r4;
  double r5;
  double d1;
  double d2;
  double d3;
  double d4;
  double d5;
  double e;
  double g1;
  double h2;
  double h3;
  double H;
  double Dax;
  double R;
  double GAP;
  double GIB;
  double TL;
  double fx;
  double fy;
  double fz;
  double XM;
  double XN;
  double XL;
  double hc;
};

/// The sines and cosines of the 15 rotation angles (psi1, phi1, alpha1, ...), in that order: computed once
/// per evaluation by trigonometry() (glibc's vector sin and cos, core/SinCos.h) and read by
/// every function below.
inline constexpr int kNumAngles = 15;
struct Trigonometry {
  double s[kNumAngles];
  double c[kNumAngles];
};
void trigonometry(const double* q, Trigonometry& T);

/// Element names (in the order of g, J) and the paper's symbol for each.
extern const char* const kElementNames[kNumElements];
extern const char* const kElementPaperSymbols[kNumElements];
extern const char* const kPointNames[kNumPoints];

/// One variant of the equations (the same elements and points in the same order).
struct Equations {
  const char* variant;   // "paper" | "corrected"
  /// The blocks of M (the connected components of its pattern; M is zero outside them):
  /// block k holds the coordinates mass_block_coordinates[mass_block_start[k] ..
  /// mass_block_start[k + 1]), ascending; blocks ordered by their first coordinate.
  int num_mass_blocks;
  const int* mass_block_start;         // num_mass_blocks + 1
  const int* mass_block_coordinates;   // n
  /// M(q) = d2E/dqd2, block by block: each block's n_k x n_k entries row-major, one block
  /// after the other (sum n_k^2 <= n^2 values).
  void (*massMatrix)(const double* q, const Trigonometry& T, const PaperSymbols& p, double* M);
  /// c(q, qd) = (d/dq dE/dqd) qd - dE/dq, so that M qdd + c = Q.
  void (*velocityTerms)(const double* q, const double* qd, const Trigonometry& T, const PaperSymbols& p,
                        double* c);
  /// Deflection g_e(q, u) of every element (kNumElements).
  void (*deflections)(const double* q, const double* u, const Trigonometry& T, const PaperSymbols& p,
                      double* g);
  /// Its rate gdot_e = dg_e/dq qd + dg_e/du ud, and the explicit rate from the inputs alone,
  /// g_input_rate_e = dg_e/du ud (the Jacobian's non-zeros only; J is never stored).
  void (*deflectionRates)(const double* q, const double* qd, const double* ud, const Trigonometry& T,
                          const PaperSymbols& p, double* gdot, double* g_input_rate);
  /// The generalized forces of element forces F_e acting along their deflections:
  /// Q = -sum_e F_e dg_e/dq (n).
  void (*elementForces)(const double* q, const Trigonometry& T, const PaperSymbols& p, const double* F,
                        double* Q);
  /// Car-body points (T5000): position and acceleration J qdd + (dJ/dt) qd.
  void (*carbodyPoints)(const double* q, const double* qd, const double* qdd, const Trigonometry& T,
                        const PaperSymbols& p, double* position, double* acceleration);
};

/// The paper's energies (App. A), PaperEquations.cpp.
extern const Equations kPaperEquations;
/// The paper's plus the second-order terms of the exact kinematics, CorrectedEquations.cpp
/// (docs/crosscheck.md).
extern const Equations kCorrectedEquations;

}  // namespace railcar::closedform::generated
