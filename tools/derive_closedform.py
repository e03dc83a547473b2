#!/usr/bin/python3
"""Derive the closed-form 27-DOF equations of motion from the paper's energies.

Source: Appendix A of the 1977 IIT/DOT report (../shared/paper/): kinetic energy E
with the Euler-angle angular velocities, potential energy V (springs with the
clearance switches delta1..delta12, gravity) and Rayleigh's dissipation D.
Lagrange's equations (4-2):  d/dt(dE/dqd) - dE/dq + dV/dq + dD/dqd = Q.

The printed equations of motion are OCR-damaged and contain typos, so they are
not transcribed: this script derives them with sympy and writes

  src/closedform/generated/PaperEquations.cpp   (C++, committed)
  docs/derived-equations.md                     (the derived equations, for docs/errata.md)

Structure of the model (see docs/model.md):
  * E = 1/2 qd^T M(q) qd; the generator emits M(q) and the velocity terms
    c(q, qd) = (d/dq (dE/dqd)) qd - dE/dq, so that M qdd + c = Q.
  * Every spring, clearance spring and damper of V and D acts on a scalar
    "deflection" g_e(q, u) that is linear in the sines of the angles, exactly as
    the paper writes it (its substitutions SAA, SCE, ...); the generator emits
    g_e, its Jacobian dg_e/dq and its explicit input rate dg_e/du * udot. The C++
    element laws (linear, clearance, viscous, Coulomb) act on g_e and gdot_e:
    V_e = 1/2 k_e g_e^2 (times delta_e for clearances),
    D_e = 1/2 c_e gdot_e^2, so Q_e = -(k_e delta_e g_e + c_e gdot_e) dg_e/dq.
  * Body points for accelerations (T5000) are paper-style positions P(q) whose
    Jacobian and convective term (dJ/dt) qd are emitted.

Usage: derive_closedform.py            regenerate the files
       derive_closedform.py --check    exit 1 if the committed files are stale
"""
import argparse
import os
import sys

import sympy as sp

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CPP_OUT = os.path.join(ROOT, "src", "closedform", "generated", "PaperEquations.cpp")
MD_OUT = os.path.join(ROOT, "docs", "derived-equations.md")

# ---------------------------------------------------------------- coordinates
# q1..q27 in the paper's order (section 4.1, eq. 4-2).
Q_NAMES = ["x1", "y1", "z1", "psi1", "phi1", "alpha1",
           "z2", "psi2", "phi2", "alpha2",
           "z3", "psi3", "phi3", "alpha3",
           "x4", "z4", "psi4", "phi4", "alpha4",
           "x5", "z5", "psi5", "phi5", "alpha5",
           "x6", "y6", "z6"]
q = sp.symbols(Q_NAMES, real=True)
qd = sp.symbols(["d" + n for n in Q_NAMES], real=True)
Q = dict(zip(Q_NAMES, q))
QD = dict(zip(Q_NAMES, qd))

# Inputs u: rail vertical V1..V8, rail lateral R9..R16 (App. C-5), coupler ys (App. A q2).
U_NAMES = ["V%d" % i for i in range(1, 9)] + ["R%d" % i for i in range(9, 17)] + ["ys"]
u = sp.symbols(U_NAMES, real=True)
ud = sp.symbols(["d" + n for n in U_NAMES], real=True)
U = dict(zip(U_NAMES, u))

# Parameters (fields of closedform::PaperSymbols, C++ names = python names).
P_NAMES = ["m1", "m2", "m3", "m4", "m5", "m6",
           "Ix1", "Iy1", "Iz1", "Ix2", "Iy2", "Iz2", "Ix3", "Iy3", "Iz3",
           "Ix4", "Iy4", "Iz4", "Ix5", "Iy5", "Iz5",
           "r1", "r2", "r3", "r4", "r5", "d1", "d2", "d3", "d4", "d5",
           "e", "g1", "h2", "h3", "H", "Dax", "R", "GAP", "GIB", "TL",
           "fx", "fy", "fz",          # freight attachment offset on the car body (x, y, z)
           "XM", "XN", "XL"]          # T5000 output points
P = {n: sp.Symbol(n, real=True) for n in P_NAMES}
globals().update(P)

S = sp.sin
C = sp.cos
x1, y1, z1, psi1, phi1, alpha1 = q[0:6]
z2, psi2, phi2, alpha2 = q[6:10]
z3, psi3, phi3, alpha3 = q[10:14]
x4, z4, psi4, phi4, alpha4 = q[14:19]
x5, z5, psi5, phi5, alpha5 = q[19:24]
x6, y6, z6 = q[24:27]


def time_derivative(expr):
    """d/dt of an expression in q (and u): chain rule with qd (and ud)."""
    out = sum(sp.diff(expr, qi) * qdi for qi, qdi in zip(q, qd))
    out += sum(sp.diff(expr, ui) * udi for ui, udi in zip(u, ud))
    return out


# ---------------------------------------------------------------- kinetic energy E
def rotational_ke(Ix, Iy, Iz, psi, phi, alpha):
    """App. A: inertial components of the angular velocity from the Euler angles,
    w1 = phid cos(psi) cos(alpha) + psid sin(alpha), w2 = psid cos(alpha) - phid cos(psi) sin(alpha),
    w3 = phid sin(psi) + alphad, and E_rot = 1/2 (Ix w1^2 + Iy w2^2 + Iz w3^2) as printed."""
    psid = time_derivative(psi)
    phid = time_derivative(phi)
    alphad = time_derivative(alpha)
    w1 = phid * C(psi) * C(alpha) + psid * S(alpha)
    w2 = psid * C(alpha) - phid * C(psi) * S(alpha)
    w3 = phid * S(psi) + alphad
    return sp.Rational(1, 2) * (Ix * w1**2 + Iy * w2**2 + Iz * w3**2)


def trans_ke(m, *coords):
    return sp.Rational(1, 2) * m * sum(time_derivative(c)**2 for c in coords)


# Bolster lateral motion follows the car-body center plate (App. A, Fig. A-2):
x2 = x1 - r1 * S(psi1) - d1 * S(alpha1)
x3 = x1 - r1 * S(psi1) + d1 * S(alpha1)

E = (rotational_ke(Ix1, Iy1, Iz1, psi1, phi1, alpha1) + trans_ke(m1, x1, y1, z1)
     + rotational_ke(Ix2, Iy2, Iz2, psi2, phi2, alpha2) + trans_ke(m2, x2, z2)
     + rotational_ke(Ix3, Iy3, Iz3, psi3, phi3, alpha3) + trans_ke(m3, x3, z3)
     + rotational_ke(Ix4, Iy4, Iz4, psi4, phi4, alpha4) + trans_ke(m4, x4, z4)
     + rotational_ke(Ix5, Iy5, Iz5, psi5, phi5, alpha5) + trans_ke(m5, x5, z5)
     + trans_ke(m6, x6, y6, z6))

# ---------------------------------------------------------------- deflections of V and D
# The paper's substitutions (App. A, before the equations of motion).
SAA = z1 - z2
SAB = S(psi1) - S(psi2)
SAC = z1 - z3
SAD = S(psi1) - S(psi3)
SAI = d1 * S(phi1)
SAM = z2 - z4
SAO = S(psi2) - S(psi4)
SAQ = d2 * S(phi2) - d4 * S(phi4)
SBA = z3 - z5
SBB = S(psi3) - S(psi5)
SBC = d3 * S(phi3) - d5 * S(phi5)
SAF = x1 - r1 * S(psi1) - d1 * S(alpha1) - x4
SAU = x1 - r1 * S(psi1) + d1 * S(alpha1) - x5
SCE = SAF - (d2 * S(alpha2) - d4 * S(alpha4)) - (r2 * S(psi2) + r4 * S(psi4))
SCF = SAF + (d2 * S(alpha2) - d4 * S(alpha4)) - (r2 * S(psi2) + r4 * S(psi4))
SCG = SAU - (d3 * S(alpha3) - d5 * S(alpha5)) - (r3 * S(psi3) + r5 * S(psi5))
SCH = SAU + (d3 * S(alpha3) - d5 * S(alpha5)) - (r3 * S(psi3) + r5 * S(psi5))
V1_, V2_, V3_, V4_, V5_, V6_, V7_, V8_ = u[0:8]
R9, R10, R11, R12, R13, R14, R15, R16 = u[8:16]
ys = u[16]

# (name, paper symbol, deflection g, paper energy term).
# Clearance elements are engaged while g < 0 (their switch delta = 1).
ELEMENTS = [
    # center plates: two vertical springs per plate at +-e (V1, V2, V7, V8)
    ("cp_front_left", "K1", SAA - e * SAB + SAI, "V1"),
    ("cp_front_right", "K2", SAA + e * SAB + SAI, "V2"),
    ("cp_rear_left", "K7", SAC - e * SAD - SAI, "V7"),
    ("cp_rear_right", "K8", SAC + e * SAD - SAI, "V8"),
    # side bearings with clearance GAP (V5, V6, V11, V12; delta1..delta4)
    ("sb_front_left", "K5 delta1", SAA - g1 * SAB + SAI + GAP, "V5"),
    ("sb_front_right", "K6 delta2", SAA + g1 * SAB + SAI + GAP, "V6"),
    ("sb_rear_left", "K11 delta3", SAC - g1 * SAD - SAI + GAP, "V11"),
    ("sb_rear_right", "K12 delta4", SAC + g1 * SAD - SAI + GAP, "V12"),
    # vertical suspension springs, 4 per truck (V13..V20)
    ("susp_front_left_fwd", "K13", SAM - h2 * SAO + SAQ, "V13"),
    ("susp_front_right_fwd", "K14", SAM + h2 * SAO + SAQ, "V14"),
    ("susp_front_left_aft", "K15", SAM - h2 * SAO - SAQ, "V15"),
    ("susp_front_right_aft", "K16", SAM + h2 * SAO - SAQ, "V16"),
    ("susp_rear_left_fwd", "K17", SBA - h3 * SBB + SBC, "V17"),
    ("susp_rear_right_fwd", "K18", SBA + h3 * SBB + SBC, "V18"),
    ("susp_rear_left_aft", "K19", SBA - h3 * SBB - SBC, "V19"),
    ("susp_rear_right_aft", "K20", SBA + h3 * SBB - SBC, "V20"),
    # bottoming springs, one per spring group (VBOM9..VBOM12; delta9..delta12)
    ("bottom_front_left", "KBOM delta9", SAM - h2 * SAO + TL, "VBOM9"),
    ("bottom_front_right", "KBOM delta10", SAM + h2 * SAO + TL, "VBOM10"),
    ("bottom_rear_left", "KBOM delta11", SBA - h3 * SBB + TL, "VBOM11"),
    ("bottom_rear_right", "KBOM delta12", SBA + h3 * SBB + TL, "VBOM12"),
    # lateral suspension springs; each pair (one per side frame) shares one deflection
    ("lat_front_fwd", "K13L+K14L", SCE, "V13L+V14L"),
    ("lat_front_aft", "K15L+K16L", SCF, "V15L+V16L"),
    ("lat_rear_fwd", "K17L+K18L", SCG, "V17L+V18L"),
    ("lat_rear_aft", "K19L+K20L", SCH, "V19L+V20L"),
    # gibs with clearance GIB (VGIB5..VGIB8; delta5..delta8): "left" = bolster displaced toward +x
    ("gib_front_left", "KGIB delta5", GIB - SAF, "VGIB5"),
    ("gib_front_right", "KGIB delta6", SAF + GIB, "VGIB6"),
    ("gib_rear_left", "KGIB delta7", GIB - SAU, "VGIB7"),
    ("gib_rear_right", "KGIB delta8", SAU + GIB, "VGIB8"),
    # vertical track springs at the wheels (V21..V28) with rail inputs V1..V8
    ("track_front_lead_left", "K21", z4 - H * S(psi4) + Dax * S(phi4) - V1_, "V21"),
    ("track_front_lead_right", "K22", z4 + H * S(psi4) + Dax * S(phi4) - V2_, "V22"),
    ("track_front_trail_left", "K23", z4 - H * S(psi4) - Dax * S(phi4) - V3_, "V23"),
    ("track_front_trail_right", "K24", z4 + H * S(psi4) - Dax * S(phi4) - V4_, "V24"),
    ("track_rear_lead_left", "K25", z5 - H * S(psi5) + Dax * S(phi5) - V5_, "V25"),
    ("track_rear_lead_right", "K26", z5 + H * S(psi5) + Dax * S(phi5) - V6_, "V26"),
    ("track_rear_trail_left", "K27", z5 - H * S(psi5) - Dax * S(phi5) - V7_, "V27"),
    ("track_rear_trail_right", "K28", z5 + H * S(psi5) - Dax * S(phi5) - V8_, "V28"),
    # lateral track springs (V21L..V28L) with rail inputs R9..R16
    ("tracklat_front_lead_left", "K21L", x4 - Dax * S(alpha4) - R * S(psi4) + R9, "V21L"),
    ("tracklat_front_lead_right", "K22L", x4 - Dax * S(alpha4) - R * S(psi4) - R10, "V22L"),
    ("tracklat_front_trail_left", "K23L", x4 + Dax * S(alpha4) - R * S(psi4) + R11, "V23L"),
    ("tracklat_front_trail_right", "K24L", x4 + Dax * S(alpha4) - R * S(psi4) - R12, "V24L"),
    ("tracklat_rear_lead_left", "K25L", x5 - Dax * S(alpha5) - R * S(psi5) + R13, "V25L"),
    ("tracklat_rear_lead_right", "K26L", x5 - Dax * S(alpha5) - R * S(psi5) - R14, "V26L"),
    ("tracklat_rear_trail_left", "K27L", x5 + Dax * S(alpha5) - R * S(psi5) + R15, "V27L"),
    ("tracklat_rear_trail_right", "K28L", x5 + Dax * S(alpha5) - R * S(psi5) - R16, "V28L"),
    # bolster/truck torsional (yaw) and pitching springs (VT24, VT35, VP24, VP35)
    ("yaw_front", "KT24", alpha2 - alpha4, "VT24"),
    ("yaw_rear", "KT35", alpha3 - alpha5, "VT35"),
    ("pitch_front", "KP24", phi2 - phi4, "VP24"),
    ("pitch_rear", "KP35", phi3 - phi5, "VP35"),
    # freight cushion (VF), tied to a body point of the car body at (fx, fy, fz) as the
    # listing's freight equations (CON30E..G) do; App. A's VF is the case fx = fy = fz = 0
    ("freight_lateral", "KF", x6 - (x1 + fz * S(psi1) - fy * S(alpha1)), "VF(x)"),
    ("freight_longitudinal", "KF", y6 - (y1 + fx * S(alpha1) - fz * S(phi1)), "VF(y)"),
    ("freight_vertical", "KF", z6 - (z1 + fy * S(phi1) - fx * S(psi1)), "VF(z)"),
    # longitudinal coupler spring-damper at the car-body CG (q2 equation: KC, CC, ys)
    ("coupler", "KC", y1 - ys, "KC(y1-ys)"),
]

# Body points of the car body for accelerations (T5000, listing 000713-000718)
# and the car-body CG. Each: (name, position expression).
POINTS = [
    ("front_vertical", z1 + XL * S(phi1)),
    ("rear_vertical", z1 - XL * S(phi1)),
    ("front_roof_lateral", x1 + XM * S(psi1) - XL * S(alpha1)),
    ("rear_roof_lateral", x1 + XM * S(psi1) + XL * S(alpha1)),
    ("front_floor_lateral", x1 - XN * S(psi1) - XL * S(alpha1)),
    ("rear_floor_lateral", x1 - XN * S(psi1) + XL * S(alpha1)),
]


# ---------------------------------------------------------------- derivation
def derive():
    n = len(q)
    # E is homogeneous quadratic in qd: M = d2E/dqd2.
    dE_dqd = [sp.diff(E, v) for v in qd]
    M = sp.Matrix(n, n, lambda i, j: sp.expand(sp.diff(dE_dqd[i], qd[j])))
    # velocity terms c = (d/dq dE/dqd) qd - dE/dq
    c = []
    for i in range(n):
        ci = sum(sp.diff(dE_dqd[i], q[j]) * qd[j] for j in range(n)) - sp.diff(E, q[i])
        c.append(sp.expand(ci))
    # check that E = 1/2 qd^T M qd exactly (no terms linear in qd)
    qdv = sp.Matrix(qd)
    assert sp.simplify(sp.expand((qdv.T * M * qdv)[0] / 2) - sp.expand(E)) == 0
    elements = []
    for name, sym, g, term in ELEMENTS:
        J = [sp.diff(g, v) for v in q]
        gt = sum(sp.diff(g, ui) * udi for ui, udi in zip(u, ud))
        elements.append((name, sym, g, J, gt, term))
    points = []
    for name, pos in POINTS:
        J = [sp.diff(pos, v) for v in q]
        conv = sp.expand(sum(time_derivative(Jj) * qd[j] for j, Jj in enumerate(J)))
        points.append((name, pos, J, conv))
    return M, c, elements, points


def cxx(expr):
    return sp.ccode(expr, standard="C99").replace("sin(", "std::sin(").replace("cos(", "std::cos(")


def emit_block(assignments, indent="  "):
    """assignments: list of (lhs, expr). Common subexpressions become locals."""
    exprs = [a[1] for a in assignments]
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), optimizations=None)
    lines = [indent + "const double %s = %s;" % (s, cxx(v)) for s, v in repl]
    for (lhs, _), r in zip(assignments, reduced):
        if r != 0:
            lines.append(indent + "%s = %s;" % (lhs, cxx(r)))
    return "\n".join(lines)


def unpack(indent="  "):
    lines = []
    for i, n_ in enumerate(Q_NAMES):
        lines.append(indent + "const double %s = q[%d]; (void)%s;" % (n_, i, n_))
    return "\n".join(lines)


def unpack_qd(indent="  "):
    return "\n".join(indent + "const double d%s = qd[%d]; (void)d%s;" % (n_, i, n_) for i, n_ in enumerate(Q_NAMES))


def unpack_params(indent="  "):
    return "\n".join(indent + "const double %s = p.%s; (void)%s;" % (n_, n_, n_) for n_ in P_NAMES)


def generate_cpp(M, c, elements, points):
    n = len(q)
    ne = len(elements)
    out = []
    out.append("// GENERATED by tools/derive_closedform.py from the energies of App. A of the 1977")
    out.append("// IIT/DOT report. Do not edit: change the generator and rerun it (a test checks")
    out.append("// that this file is up to date).")
    out.append('#include "closedform/generated/PaperEquations.h"')
    out.append("")
    out.append("#include <cmath>")
    out.append("")
    out.append("namespace railcar::closedform::generated {")
    out.append("")
    out.append("const char* const kElementNames[kNumElements] = {")
    for name, *_ in elements:
        out.append('    "%s",' % name)
    out.append("};")
    out.append("")
    out.append("const char* const kElementPaperSymbols[kNumElements] = {")
    for _, sym, *_ in elements:
        out.append('    "%s",' % sym)
    out.append("};")
    out.append("")
    out.append("const char* const kPointNames[kNumPoints] = {")
    for name, *_ in points:
        out.append('    "%s",' % name)
    out.append("};")
    out.append("")
    # mass matrix
    out.append("void massMatrix(const double* q, const PaperSymbols& p, double* M) {")
    out.append(unpack())
    out.append(unpack_params())
    out.append("  for (int i = 0; i < %d; ++i) M[i] = 0.0;" % (n * n))
    assigns = [("M[%d]" % (i * n + j), M[i, j]) for i in range(n) for j in range(n) if M[i, j] != 0]
    out.append(emit_block(assigns))
    out.append("}")
    out.append("")
    out.append("void velocityTerms(const double* q, const double* qd, const PaperSymbols& p, double* c) {")
    out.append(unpack())
    out.append(unpack_qd())
    out.append(unpack_params())
    out.append("  for (int i = 0; i < %d; ++i) c[i] = 0.0;" % n)
    out.append(emit_block([("c[%d]" % i, c[i]) for i in range(n) if c[i] != 0]))
    out.append("}")
    out.append("")
    out.append("void deflections(const double* q, const double* u, const double* ud, const PaperSymbols& p,")
    out.append("                 double* g, double* J, double* g_input_rate) {")
    out.append(unpack())
    out.append(unpack_params())
    out.append("\n".join("  const double %s = u[%d]; (void)%s;" % (nm, i, nm) for i, nm in enumerate(U_NAMES)))
    out.append("\n".join("  const double d%s = ud[%d]; (void)d%s;" % (nm, i, nm) for i, nm in enumerate(U_NAMES)))
    out.append("  for (int i = 0; i < %d; ++i) J[i] = 0.0;" % (ne * n))
    assigns = []
    for k, (name, sym, g, J, gt, term) in enumerate(elements):
        assigns.append(("g[%d]" % k, g))
        for j in range(n):
            if J[j] != 0:
                assigns.append(("J[%d]" % (k * n + j), J[j]))
        assigns.append(("g_input_rate[%d]" % k, gt))
    # g_input_rate must be written even when zero
    lines = emit_block(assigns)
    out.append("  for (int i = 0; i < %d; ++i) g_input_rate[i] = 0.0;" % ne)
    out.append(lines)
    out.append("}")
    out.append("")
    out.append("void carbodyPoints(const double* q, const double* qd, const PaperSymbols& p,")
    out.append("                   double* position, double* J, double* convective) {")
    out.append(unpack())
    out.append(unpack_qd())
    out.append(unpack_params())
    out.append("  for (int i = 0; i < %d; ++i) J[i] = 0.0;" % (len(points) * n))
    assigns = []
    for k, (name, pos, J, conv) in enumerate(points):
        assigns.append(("position[%d]" % k, pos))
        for j in range(n):
            if J[j] != 0:
                assigns.append(("J[%d]" % (k * n + j), J[j]))
        assigns.append(("convective[%d]" % k, conv))
    out.append("  for (int i = 0; i < %d; ++i) convective[i] = 0.0;" % len(points))
    out.append(emit_block(assigns))
    out.append("}")
    out.append("")
    out.append("}  // namespace railcar::closedform::generated")
    return "\n".join(out) + "\n"


def generate_header(elements, points):
    ne = len(elements)
    lines = [
        "#pragma once",
        "// Interface of the generated closed-form equations (tools/derive_closedform.py).",
        "// Arrays are row-major; n = 27 coordinates in the paper's order (q1..q27).",
        "namespace railcar::closedform::generated {",
        "",
        "inline constexpr int kNumCoordinates = %d;" % len(q),
        "inline constexpr int kNumInputs = %d;  // V1..V8, R9..R16, ys" % len(u),
        "inline constexpr int kNumElements = %d;" % ne,
        "inline constexpr int kNumPoints = %d;" % len(points),
        "",
        "/// Every symbol of the paper the equations use (App. A notation).",
        "struct PaperSymbols {",
    ]
    for n_ in P_NAMES:
        lines.append("  double %s;" % n_)
    lines += [
        "};",
        "",
        "/// Element names (in the order of g, J) and the paper's symbol for each.",
        "extern const char* const kElementNames[kNumElements];",
        "extern const char* const kElementPaperSymbols[kNumElements];",
        "extern const char* const kPointNames[kNumPoints];",
        "",
        "/// M(q) = d2E/dqd2 (n x n).",
        "void massMatrix(const double* q, const PaperSymbols& p, double* M);",
        "/// c(q, qd) = (d/dq dE/dqd) qd - dE/dq, so that M qdd + c = Q.",
        "void velocityTerms(const double* q, const double* qd, const PaperSymbols& p, double* c);",
        "/// Deflection g_e(q, u) of every element, its Jacobian dg_e/dq (kNumElements x n)",
        "/// and its explicit rate from the inputs, dg_e/du * ud.",
        "void deflections(const double* q, const double* u, const double* ud, const PaperSymbols& p,",
        "                 double* g, double* J, double* g_input_rate);",
        "/// Car-body points (T5000): position, Jacobian (kNumPoints x n) and (dJ/dt) qd.",
        "void carbodyPoints(const double* q, const double* qd, const PaperSymbols& p,",
        "                   double* position, double* J, double* convective);",
        "",
        "}  // namespace railcar::closedform::generated",
    ]
    return "\n".join(lines) + "\n"


def generate_markdown(M, c, elements):
    n = len(q)
    out = ["# Derived equations of motion (paper variant)", "",
           "Generated by `tools/derive_closedform.py` from the energies of Appendix A; do not edit.",
           "Each equation reads  sum_j M_ij qdd_j + c_i + sum_e F_e dg_e/dq_i + m_i g [z coordinates] = 0,",
           "where F_e = K_e g_e (springs; times delta_e for clearance springs) + C_e gdot_e (dampers).",
           "The deflections g_e are listed once at the end; docs/errata.md compares these",
           "equations with the printed ones.", ""]
    for i in range(n):
        out.append("## q%d = %s" % (i + 1, Q_NAMES[i]))
        out.append("")
        out.append("Inertia terms (M_ij qdd_j):")
        out.append("")
        for j in range(n):
            if M[i, j] != 0:
                out.append("- `(%s) * dd%s`" % (sp.factor(M[i, j]), Q_NAMES[j]))
        if c[i] != 0:
            out.append("")
            out.append("Velocity terms c_i:")
            out.append("")
            out.append("```")
            out.append(str(sp.factor_terms(c[i])))
            out.append("```")
        out.append("")
        out.append("Element terms (F_e * dg_e/dq_i):")
        out.append("")
        for name, sym, g, J, gt, term in elements:
            if J[i] != 0:
                out.append("- %s (`%s`, %s): `%s`" % (name, sym, term, sp.simplify(J[i])))
        out.append("")
    out.append("## Deflections g_e")
    out.append("")
    out.append("| element | paper | g_e |")
    out.append("|---|---|---|")
    for name, sym, g, J, gt, term in elements:
        out.append("| %s | %s (%s) | `%s` |" % (name, sym, term, g))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="fail if the committed files are stale")
    args = ap.parse_args()
    M, c, elements, points = derive()
    files = {
        CPP_OUT: generate_cpp(M, c, elements, points),
        CPP_OUT.replace(".cpp", ".h"): generate_header(elements, points),
        MD_OUT: generate_markdown(M, c, elements),
    }
    stale = []
    for path, text in files.items():
        old = open(path).read() if os.path.exists(path) else None
        if old != text:
            stale.append(os.path.relpath(path, ROOT))
            if not args.check:
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w") as f:
                    f.write(text)
    if args.check:
        if stale:
            print("stale generated files (run tools/derive_closedform.py): " + ", ".join(stale))
            return 1
        print("generated closed-form files are up to date")
        return 0
    print("wrote: " + (", ".join(stale) if stale else "nothing (up to date)"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
