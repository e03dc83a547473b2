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
    c(q, qd) = (d/dq (dE/dqd)) qd - dE/dq, so that M qdd + c = Q; c is generated
    from E's velocity components (E = 1/2 sum m_k v_k^2, velocity_terms()), not
    expanded, and asserted equal to the expanded c.
  * Every spring, clearance spring and damper of V and D acts on a scalar
    "deflection" g_e(q, u) that is linear in the sines of the angles, exactly as
    the paper writes it (its substitutions SAA, SCE, ...); the generator emits
    g_e, its rate gdot_e = dg_e/dq qd + dg_e/du udot, the explicit input rate
    dg_e/du * udot, and the generalized forces -sum_e F_e dg_e/dq of given element
    forces, all from the non-zeros of the Jacobian (never stored; the forces with
    the shared lever arms collected, grouped_by_coefficient()). The C++
    element laws (linear, clearance, viscous, Coulomb) act on g_e and gdot_e:
    V_e = 1/2 k_e g_e^2 (times delta_e for clearances),
    D_e = 1/2 c_e gdot_e^2, so Q_e = -(k_e delta_e g_e + c_e gdot_e) dg_e/dq.
  * Body points for accelerations (T5000) are paper-style positions P(q); their
    acceleration J qdd + (dJ/dt) qd is emitted.
  * Cost per evaluation (issue 16, docs/performance.md): every function reads the
    sines and cosines of the 15 angles from one table (trigonometry(), once per
    evaluation, by glibc's vector sin/cos: core/SinCos.h); M is written block by block (the connected components of its
    pattern, emitted as tables for closedform/MassBlocks).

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
QDD = sp.symbols(["dd" + n for n in Q_NAMES], real=True)   # accelerations (carbodyPoints)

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
           "XM", "XN", "XL",          # T5000 output points
           "hc"]                      # car-body CG above the rail top (corrected variant only)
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
def rotational_velocities(Ix, Iy, Iz, psi, phi, alpha):
    """App. A: inertial components of the angular velocity from the Euler angles,
    w1 = phid cos(psi) cos(alpha) + psid sin(alpha), w2 = psid cos(alpha) - phid cos(psi) sin(alpha),
    w3 = phid sin(psi) + alphad, each with its moment of inertia: [(Ix, w1), (Iy, w2), (Iz, w3)]
    (E_rot = 1/2 (Ix w1^2 + Iy w2^2 + Iz w3^2) as printed)."""
    psid = time_derivative(psi)
    phid = time_derivative(phi)
    alphad = time_derivative(alpha)
    w1 = phid * C(psi) * C(alpha) + psid * S(alpha)
    w2 = psid * C(alpha) - phid * C(psi) * S(alpha)
    w3 = phid * S(psi) + alphad
    return [(Ix, w1), (Iy, w2), (Iz, w3)]


def translational_velocities(m, *coords):
    return [(m, time_derivative(c_)) for c_ in coords]


def kinetic_energy(components):
    """E = 1/2 sum_k m_k v_k^2 of velocity components [(m_k, v_k)], each v_k linear in qd."""
    return sum(sp.Rational(1, 2) * m_ * v_**2 for m_, v_ in components)


def trans_ke(m, *coords):
    return sp.Rational(1, 2) * m * sum(time_derivative(c)**2 for c in coords)


# Bolster lateral motion follows the car-body center plate (App. A, Fig. A-2):
x2 = x1 - r1 * S(psi1) - d1 * S(alpha1)
x3 = x1 - r1 * S(psi1) + d1 * S(alpha1)

KE_COMPONENTS = (rotational_velocities(Ix1, Iy1, Iz1, psi1, phi1, alpha1) + translational_velocities(m1, x1, y1, z1)
                 + rotational_velocities(Ix2, Iy2, Iz2, psi2, phi2, alpha2) + translational_velocities(m2, x2, z2)
                 + rotational_velocities(Ix3, Iy3, Iz3, psi3, phi3, alpha3) + translational_velocities(m3, x3, z3)
                 + rotational_velocities(Ix4, Iy4, Iz4, psi4, phi4, alpha4) + translational_velocities(m4, x4, z4)
                 + rotational_velocities(Ix5, Iy5, Iz5, psi5, phi5, alpha5) + translational_velocities(m5, x5, z5)
                 + translational_velocities(m6, x6, y6, z6))
E = kinetic_energy(KE_COMPONENTS)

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


# ================================================================ corrected variant
# The Simbody engine (src/simbody/, docs/simbody.md) measures every element on exact point
# kinematics. The corrected variant adds to each paper deflection g_e the difference
# between the exact deflection and the paper's, expanded to second order in the rotation
# angles with the translations kept exact (T2 below), and does the same for the bolster's
# CG in the kinetic energy. Second order in the angles is what a preload times a
# deflection needs to give first-order forces (the "geometric stiffness"), and keeping the
# translations exact makes the expansion hold about any static equilibrium with zero
# angles (the loaded car's equilibrium on level track), so the linearized equations of
# the corrected variant and of Simbody agree there (docs/crosscheck.md).
ANGLES = [psi1, phi1, alpha1, psi2, phi2, alpha2, psi3, phi3, alpha3,
          psi4, phi4, alpha4, psi5, phi5, alpha5]
eps = sp.Symbol("eps", real=True)

# The generated functions read the sines and cosines of the angles from one table filled once
# per evaluation (generated::trigonometry), not each from its own std::sin/std::cos calls.
ANGLE_NAMES = [str(a) for a in ANGLES]
TRIG = {}
for a in ANGLES:
    TRIG[S(a)] = sp.Symbol("s_" + str(a), real=True)
    TRIG[C(a)] = sp.Symbol("c_" + str(a), real=True)


def tabulated(expr):
    """expr with sin(angle), cos(angle) replaced by the trigonometry table's entries."""
    out = sp.sympify(expr).xreplace(TRIG)
    left = out.atoms(sp.sin, sp.cos)
    assert not left, "trigonometric terms outside the table: %s" % left
    return out


def T2(expr):
    """Second-order Taylor polynomial in the rotation angles (translations exact)."""
    f = expr.subs({a: eps * a for a in ANGLES}, simultaneous=True)
    d1_ = sp.diff(f, eps)
    d2_ = sp.diff(d1_, eps)
    return sp.expand(f.subs(eps, 0) + d1_.subs(eps, 0) + d2_.subs(eps, 0) / 2)


def Rx(a):
    return sp.Matrix([[1, 0, 0], [0, C(a), -S(a)], [0, S(a), C(a)]])


def Ry(a):
    return sp.Matrix([[C(a), 0, S(a)], [0, 1, 0], [-S(a), 0, C(a)]])


def Rz(a):
    return sp.Matrix([[C(a), -S(a), 0], [S(a), C(a), 0], [0, 0, 1]])


def sim(x, y, z):
    """Paper vector (x left, y forward, z up) -> Simbody's (X = -x), src/simbody/Frames.h."""
    return sp.Matrix([-x, y, z])


def body_xyz(psi, phi, alpha):
    """Bolster and truck orientation: Simbody Gimbal, body-fixed X-Y-Z of (phi, -psi, -alpha)."""
    return Rx(phi) * Ry(-psi) * Rz(-alpha)


# Car body: CG at (x1, y1, z1) from its free position hc above the rail; orientation
# body-fixed Z-Y-X (yaw, roll, pitch) = Rz(-alpha1) Ry(-psi1) Rx(phi1). The bolsters hang
# from the frame A = Rz(-alpha1) Ry(-psi1) (yaw and roll only), whose origin is the CG slid
# back along A's longitudinal axis to Y = 0 (SimbodyModel.cpp, docs/simbody.md).
R_A = Rz(-alpha1) * Ry(-psi1)
R_C = R_A * Rx(phi1)
CG_C = sp.Matrix([-x1, y1, hc + z1])
_ey = R_A * sp.Matrix([0, 1, 0])
A0 = CG_C - (y1 / _ey[1]) * _ey
_eA = R_A * sp.Matrix([0, 0, 1])


def bolster_body(i):
    """(rotation, CG) of bolster i: its center-plate point slides along A's vertical through
    the car's plate point; its CG height is the coordinate z2 (z3) exactly."""
    dd = d1 if i == 0 else -d1
    zb, psi, phi, alpha = (z2, psi2, phi2, alpha2) if i == 0 else (z3, psi3, phi3, alpha3)
    rb = r2 if i == 0 else r3
    R_B = body_xyz(psi, phi, alpha)
    P1 = A0 + R_A * sp.Matrix([0, dd, -r1])
    c = R_B * sp.Matrix([0, 0, rb])
    s = (hc - r1 - rb + zb - P1[2] + c[2]) / _eA[2]   # free bolster CG height hc - r1 - rb
    return R_B, P1 + s * _eA - c


def truck_body(i):
    dd = d1 if i == 0 else -d1
    x, z, psi, phi, alpha = (x4, z4, psi4, phi4, alpha4) if i == 0 else (x5, z5, psi5, phi5, alpha5)
    return body_xyz(psi, phi, alpha), sp.Matrix([-x, dd, R + z])


BODIES_B = [bolster_body(0), bolster_body(1)]
BODIES_T = [truck_body(0), truck_body(1)]
FREIGHT_ORIGIN = sp.Matrix([0, 0, hc]) + sim(fx, fy, fz) + sim(x6, y6, z6)
UP = sp.Matrix([0, 0, 1])
LAT = sp.Matrix([-1, 0, 0])     # the paper's +x in Simbody's frame


def point(body, px, py, pz):
    R_, cg = body
    return cg + R_ * sim(px, py, pz)


CAR = (R_C, CG_C)
ZERO = {v: 0 for v in q}


def free(expr):
    """Separation measured from the free-length configuration (every q = 0, no input)."""
    return expr - expr.subs(ZERO).subs({v: 0 for v in u})


def exact_deflections():
    """Each Simbody element's deflection (src/simbody/forces/*.h), by closed-form name."""
    g = {}
    for i, end in enumerate(["front", "rear"]):
        B, T = BODIES_B[i], BODIES_T[i]
        sgn = 1 if i == 0 else -1
        rb = r2 if i == 0 else r3
        for side, sx in (("left", 1), ("right", -1)):
            # center plate (CenterPlate.h): car point minus bolster point, ground vertical
            cp = (point(CAR, sx * e, sgn * d1, -r1) - point(B, sx * e, 0, rb)).dot(UP)
            g["cp_%s_%s" % (end, side)] = free(cp)
            sb = (point(CAR, sx * g1, sgn * d1, -r1) - point(B, sx * g1, 0, rb)).dot(UP)
            g["sb_%s_%s" % (end, side)] = GAP + free(sb)
            h = h2 if i == 0 else h3
            dB = d2 if i == 0 else d3
            dT = d4 if i == 0 else d5
            rT = r4 if i == 0 else r5
            nT = T[0] * UP      # the truck's vertical (SuspensionSpringGroup.h)
            for fa, sy in (("fwd", 1), ("aft", -1)):
                sp_ = (point(B, sx * h, sy * dB, 0) - point(T, sx * h, sy * dT, rT)).dot(nT)
                g["susp_%s_%s_%s" % (end, side, fa)] = free(sp_)
            bot = (point(B, sx * h, 0, 0) - point(T, sx * h, 0, rT)).dot(nT)
            g["bottom_%s_%s" % (end, side)] = TL + free(bot)
            # gib (GibClearance.h): bolster plate point against the truck CG, ground lateral
            xrel = (point(B, 0, 0, rb) - point(T, 0, 0, 0)).dot(LAT)
            g["gib_%s_%s" % (end, side)] = GIB + (-1 if side == "left" else 1) * free(xrel)
        for fa, sy in (("fwd", 1), ("aft", -1)):
            # lateral springs (LateralSuspensionSpring.h): one per side frame; the closed
            # form lumps the pair into one element on the mean deflection (stiffness 2k)
            h = h2 if i == 0 else h3
            dB = d2 if i == 0 else d3
            dT = d4 if i == 0 else d5
            rT = r4 if i == 0 else r5
            pair = [free((point(B, sx * h, sy * dB, 0) - point(T, sx * h, sy * dT, rT)).dot(LAT))
                    for sx in (1, -1)]
            g["lat_%s_%s" % (end, fa)] = (pair[0] + pair[1]) / 2
        # wheels (TrackSpring.h): contact point on the truck, ground vertical / lateral
        for w, (pos, side) in enumerate([("lead", "left"), ("lead", "right"), ("trail", "left"), ("trail", "right")]):
            sx = 1 if side == "left" else -1
            sy = 1 if pos == "lead" else -1
            c = point(T, sx * H, sy * Dax, -R)
            Vi = u[4 * i + w]
            Ri = u[8 + 4 * i + w]
            g["track_%s_%s_%s" % (end, pos, side)] = free(c.dot(UP)) - Vi
            g["tracklat_%s_%s_%s" % (end, pos, side)] = free(c.dot(LAT)) + (Ri if side == "left" else -Ri)
        # yaw and pitch springs (BolsterTruckAngularSpring.h): body-fixed X-Y-Z angles of
        # the bolster relative to the truck; pitch g = theta_X, yaw g = -theta_Z
        Rr = T[0].T * B[0]
        g["yaw_%s" % end] = -sp.atan(-Rr[0, 1] / Rr[0, 0])
        g["pitch_%s" % end] = sp.atan(-Rr[1, 2] / Rr[2, 2])
    # freight cushion (FreightCushion.h): freight origin against the car's attachment point
    # along the car body's axes (lateral, longitudinal, vertical)
    rel = FREIGHT_ORIGIN - point(CAR, fx, fy, fz)
    for name, axis in (("freight_lateral", LAT), ("freight_longitudinal", sp.Matrix([0, 1, 0])),
                       ("freight_vertical", UP)):
        g[name] = free((R_C * axis).dot(rel))
    g["coupler"] = y1 - ys
    return g


def corrected_elements():
    """(name, symbol, corrected deflection, term, correction) in the paper's order."""
    exact = exact_deflections()
    out = []
    for name, sym, g, term in ELEMENTS:
        delta = sp.expand(T2(exact[name]) - T2(g))
        out.append((name, sym, g + delta, term, delta))
    return out


def corrected_kinetic_energy():
    """E with the bolster CGs where Simbody has them (T2 of the exact positions); the paper
    puts them at the car body's center-plate points (x2, x3; no longitudinal motion).
    The rotational terms stay the paper's: they agree with Simbody's at zero angles."""
    extra = 0
    corrections = []
    components = list(KE_COMPONENTS)
    for i, (m, xp) in enumerate(((m2, x2), (m3, x3))):
        cg = BODIES_B[i][1]
        dx = sp.expand(T2(-cg[0]) - T2(xp))
        dy = sp.expand(T2(cg[1]) - (d1 if i == 0 else -d1))
        corrections.append(("bolster_%s_cg_lateral" % ("front" if i == 0 else "rear"), dx))
        corrections.append(("bolster_%s_cg_longitudinal" % ("front" if i == 0 else "rear"), dy))
        # E_trans(corrected) - E_trans(paper) for this bolster
        extra += (trans_ke(m, xp + dx) - trans_ke(m, xp)) + trans_ke(m, dy)
        components[components.index((m, time_derivative(xp)))] = (m, time_derivative(xp + dx))
        components.append((m, time_derivative(dy)))
    return E + extra, corrections, components


def corrected_points():
    pts = {}
    for k, (px, py, pz) in enumerate([(0, XL, 0), (0, -XL, 0), (0, XL, XM), (0, -XL, XM),
                                      (0, XL, -XN), (0, -XL, -XN)]):
        p = point(CAR, px, py, pz)
        pts[POINTS[k][0]] = (p.dot(UP) - hc) if k < 2 else p.dot(LAT)
    out = []
    for name, pos in POINTS:
        out.append((name, pos + sp.expand(T2(pts[name]) - T2(pos))))
    return out


# ---------------------------------------------------------------- derivation
def velocity_terms(components):
    """c of E = 1/2 sum_k m_k v_k^2 (v_k = sum_l A_kl qd_l) from the components, not expanded:
    c_i = sum_k m_k (a_k A_ki + v_k (dA_ki/dt - dv_k/dq_i)), a_k = sum_l (dA_kl/dt) qd_l, the
    velocity's rate at zero acceleration (d/dt dE/dqd_i = sum_k m_k (vdot_k A_ki + v_k dA_ki/dt)
    and dE/dq_i = sum_k m_k v_k dv_k/dq_i). Each v_k and a_k stays one subexpression for the
    common-subexpression pass: about half the operations of the expanded c."""
    n = len(q)
    c = [0] * n
    for m_, v_ in components:
        a_ = sum(sp.diff(v_, qj) * qdj for qj, qdj in zip(q, qd))
        for i in range(n):
            A = sp.diff(v_, qd[i])
            R = sp.expand(sum(sp.diff(A, qj) * qdj for qj, qdj in zip(q, qd)) - sp.diff(v_, q[i]))
            if A != 0:
                c[i] += m_ * a_ * A
            if R != 0:
                c[i] += m_ * v_ * R
    return c


def derive(E_, components, element_list, point_list):
    """M, c of the kinetic energy E_ (and c again from its velocity components, as generated);
    deflection Jacobians and input rates of the elements [(name, symbol, g, term), ...];
    Jacobians and convective terms of the points."""
    n = len(q)
    # E is homogeneous quadratic in qd: M = d2E/dqd2.
    dE_dqd = [sp.diff(E_, v) for v in qd]
    M = sp.Matrix(n, n, lambda i, j: sp.expand(sp.diff(dE_dqd[i], qd[j])))
    # velocity terms c = (d/dq dE/dqd) qd - dE/dq
    c = []
    for i in range(n):
        ci = sum(sp.diff(dE_dqd[i], q[j]) * qd[j] for j in range(n)) - sp.diff(E_, q[i])
        c.append(sp.expand(ci))
    # check that E = 1/2 qd^T M qd exactly (no terms linear in qd)
    qdv = sp.Matrix(qd)
    assert sp.expand((qdv.T * M * qdv)[0] / 2 - sp.expand(E_)) == 0
    # the velocity components are E's, and the c generated from them is the c above
    assert sp.expand(kinetic_energy(components) - E_) == 0
    c_components = velocity_terms(components)
    for i in range(n):
        assert sp.expand(c_components[i] - c[i]) == 0, "velocity term %d" % i
    elements = []
    for name, sym, g, term in element_list:
        J = [sp.diff(g, v) for v in q]
        gt = sum(sp.diff(g, ui) * udi for ui, udi in zip(u, ud))
        elements.append((name, sym, g, J, gt, term))
    points = []
    for name, pos in point_list:
        J = [sp.diff(pos, v) for v in q]
        conv = sp.expand(sum(time_derivative(Jj) * qd[j] for j, Jj in enumerate(J)))
        points.append((name, pos, J, conv))
    return M, c, c_components, elements, points


def cxx(expr):
    return sp.ccode(expr, standard="C99").replace("sin(", "std::sin(").replace("cos(", "std::cos(")


def emit_block(assignments, indent="  ", write_zeros=False):
    """assignments: list of (lhs, expr). Common subexpressions become locals; lhs with a zero
    expression are left alone unless write_zeros."""
    exprs = [tabulated(a[1]) for a in assignments]
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), optimizations=None)
    lines = [indent + "const double %s = %s;" % (s, cxx(v)) for s, v in repl]
    for (lhs, _), r in zip(assignments, reduced):
        if r != 0 or write_zeros:
            lines.append(indent + "%s = %s;" % (lhs, cxx(r) if r != 0 else "0.0"))
    return "\n".join(lines)


def grouped_by_coefficient(pairs):
    """sum_k a_k F_k with the terms of the a_k collected: sum over each distinct term t of
    t (sum of n_k F_k), n_k its numeric factor in a_k. Many elements share a lever arm (e cos psi1
    for the four center-plate springs, up to sign): one product per arm, not one per element."""
    groups = {}
    for a, F in pairs:
        for term in sp.Add.make_args(sp.expand(a)):
            if term == 0:
                continue
            num, rest = term.as_coeff_Mul()
            groups.setdefault(rest, []).append(num * F)
    return sp.Add(*[rest * sp.Add(*fs) for rest, fs in groups.items()])


def unpack(indent="  "):
    lines = []
    for i, n_ in enumerate(Q_NAMES):
        lines.append(indent + "const double %s = q[%d]; (void)%s;" % (n_, i, n_))
    return "\n".join(lines)


def unpack_qd(indent="  "):
    return "\n".join(indent + "const double d%s = qd[%d]; (void)d%s;" % (n_, i, n_) for i, n_ in enumerate(Q_NAMES))


def unpack_trig(indent="  "):
    return "\n".join(indent + "const double s_%s = T.s[%d], c_%s = T.c[%d]; (void)s_%s; (void)c_%s;"
                     % (a, i, a, i, a, a) for i, a in enumerate(ANGLE_NAMES))


def unpack_params(indent="  "):
    return "\n".join(indent + "const double %s = p.%s; (void)%s;" % (n_, n_, n_) for n_ in P_NAMES)


def mass_blocks(M):
    """The connected components of M's pattern, each ascending, ordered by their first
    coordinate: the blocks massMatrix writes and MassBlocks solves."""
    n = M.shape[0]
    component = list(range(n))

    def root(i):
        while component[i] != i:
            i = component[i]
        return i

    for i in range(n):
        for j in range(n):
            if M[i, j] != 0 or M[j, i] != 0:
                component[root(j)] = root(i)
    blocks = {}
    for i in range(n):
        blocks.setdefault(root(i), []).append(i)
    return sorted(blocks.values())


def generate_cpp(M, c, elements, points, variant):
    """variant "paper" (also defines the name tables) or "corrected"."""
    n = len(q)
    ne = len(elements)
    out = []
    out.append("// GENERATED by tools/derive_closedform.py (%s variant). Do not edit: change the" % variant)
    out.append("// generator and rerun it (a test checks that this file is up to date).")
    if variant == "paper":
        out.append("// The energies of App. A of the 1977 IIT/DOT report, as printed (errata: docs/errata.md).")
    else:
        out.append("// The paper's energies plus the second-order terms of the exact point kinematics of the")
        out.append("// Simbody model (docs/crosscheck.md, docs/derived-corrections.md).")
    out.append('#include "closedform/generated/PaperEquations.h"')
    out.append("")
    out.append("#include <cmath>")
    if variant == "paper":
        out.append("")
        out.append('#include "core/SinCos.h"')
    out.append("")
    out.append("namespace railcar::closedform::generated {")
    out.append("")
    if variant == "paper":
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
    if variant == "paper":
        out.append("void trigonometry(const double* q, Trigonometry& T) {")
        # the angles gathered, then all their sines and cosines by the vector library, several
        # angles per call (core/SinCos.h)
        out.append("  const double angles[kNumAngles] = {%s};" % ", ".join("q[%d]" % Q_NAMES.index(a) for a in ANGLE_NAMES))
        out.append("  railcar::sinCos(angles, kNumAngles, T.s, T.c);")
        out.append("}")
        out.append("")
    out.append("namespace %s {" % variant)
    out.append("")
    # mass matrix, block by block (the connected components of its pattern), each block dense
    blocks = mass_blocks(M)
    out.append("const int kMassBlockStart[%d] = {%s};" % (len(blocks) + 1, ", ".join(
        str(sum(len(b) for b in blocks[:k])) for k in range(len(blocks) + 1))))
    out.append("const int kMassBlockCoordinates[%d] = {%s};" % (n, ", ".join(str(i) for b in blocks for i in b)))
    out.append("")
    def function(signature, *parts):
        """One generated function: its signature lines, then the locals and the body."""
        out.extend(signature)
        out.extend(parts)
        out.extend(["}", ""])

    u_locals = "\n".join("  const double %s = u[%d]; (void)%s;" % (nm, i, nm) for i, nm in enumerate(U_NAMES))
    ud_locals = "\n".join("  const double d%s = ud[%d]; (void)d%s;" % (nm, i, nm) for i, nm in enumerate(U_NAMES))
    qdd_locals = "\n".join("  const double dd%s = qdd[%d]; (void)dd%s;" % (n_, i, n_) for i, n_ in enumerate(Q_NAMES))
    assigns, offset = [], 0
    for b in blocks:
        assigns += [("M[%d]" % (offset + a * len(b) + c), M[i, j]) for a, i in enumerate(b) for c, j in enumerate(b)]
        offset += len(b) ** 2
    function(["void massMatrix(const double* q, const Trigonometry& T, const PaperSymbols& p, double* M) {"],
             unpack(), unpack_trig(), unpack_params(), emit_block(assigns, write_zeros=True))
    function(["void velocityTerms(const double* q, const double* qd, const Trigonometry& T, const PaperSymbols& p,",
              "                   double* c) {"],
             unpack(), unpack_trig(), unpack_qd(), unpack_params(),
             "  for (int i = 0; i < %d; ++i) c[i] = 0.0;" % n,
             emit_block([("c[%d]" % i, c[i]) for i in range(n) if c[i] != 0]))
    # The element Jacobians J = dg/dq are sparse (a few coordinates per element): they are never
    # stored; the generated code forms gdot = J qd + dg/du ud and Q = -J^T F from their non-zeros.
    function(["void deflections(const double* q, const double* u, const Trigonometry& T, const PaperSymbols& p,",
              "                 double* g) {"],
             unpack(), unpack_trig(), unpack_params(), u_locals,
             emit_block([("g[%d]" % k, el[2]) for k, el in enumerate(elements)], write_zeros=True))
    assigns = []
    for k, (name, sym, g, J, gt, term) in enumerate(elements):
        assigns.append(("gdot[%d]" % k, sp.Add(*[J[j] * qd[j] for j in range(n) if J[j] != 0]) + gt))
        assigns.append(("g_input_rate[%d]" % k, gt))
    function(["void deflectionRates(const double* q, const double* qd, const double* ud, const Trigonometry& T,",
              "                     const PaperSymbols& p, double* gdot, double* g_input_rate) {"],
             unpack(), unpack_trig(), unpack_qd(), unpack_params(), ud_locals, emit_block(assigns, write_zeros=True))
    Fs = sp.symbols("F0:%d" % ne, real=True)
    assigns = [("Q[%d]" % j, -grouped_by_coefficient([(el[3][j], Fs[k]) for k, el in enumerate(elements)]))
               for j in range(n)]
    function(["void elementForces(const double* q, const Trigonometry& T, const PaperSymbols& p, const double* F,",
              "                   double* Q) {"],
             unpack(), unpack_trig(), unpack_params(), "\n".join("  const double F%d = F[%d];" % (k, k) for k in range(ne)),
             emit_block(assigns, write_zeros=True))
    assigns = []
    for k, (name, pos, J, conv) in enumerate(points):
        assigns.append(("position[%d]" % k, pos))
        assigns.append(("acceleration[%d]" % k, sp.Add(*[J[j] * QDD[j] for j in range(n) if J[j] != 0]) + conv))
    function(["void carbodyPoints(const double* q, const double* qd, const double* qdd, const Trigonometry& T,",
              "                   const PaperSymbols& p, double* position, double* acceleration) {"],
             unpack(), unpack_trig(), unpack_qd(), qdd_locals, unpack_params(), emit_block(assigns, write_zeros=True))
    out.append("}  // namespace %s" % variant)
    out.append("")
    out.append("const Equations k%sEquations = {\"%s\", %d, %s::kMassBlockStart, %s::kMassBlockCoordinates,"
               % (variant.capitalize(), variant, len(blocks), variant, variant))
    out.append("                                  %s::massMatrix, %s::velocityTerms, %s::deflections,"
               % (variant, variant, variant))
    out.append("                                  %s::deflectionRates, %s::elementForces, %s::carbodyPoints};"
               % (variant, variant, variant))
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
        "/// The sines and cosines of the %d rotation angles (%s), in that order: computed once" % (len(ANGLE_NAMES), ", ".join(ANGLE_NAMES[:3]) + ", ..."),
        "/// per evaluation by trigonometry() (glibc's vector sin and cos, core/SinCos.h) and read by",
        "/// every function below.",
        "inline constexpr int kNumAngles = %d;" % len(ANGLE_NAMES),
        "struct Trigonometry {",
        "  double s[kNumAngles];",
        "  double c[kNumAngles];",
        "};",
        "void trigonometry(const double* q, Trigonometry& T);",
        "",
        "/// Element names (in the order of g, J) and the paper's symbol for each.",
        "extern const char* const kElementNames[kNumElements];",
        "extern const char* const kElementPaperSymbols[kNumElements];",
        "extern const char* const kPointNames[kNumPoints];",
        "",
        "/// One variant of the equations (the same elements and points in the same order).",
        "struct Equations {",
        "  const char* variant;   // \"paper\" | \"corrected\"",
        "  /// The blocks of M (the connected components of its pattern; M is zero outside them):",
        "  /// block k holds the coordinates mass_block_coordinates[mass_block_start[k] ..",
        "  /// mass_block_start[k + 1]), ascending; blocks ordered by their first coordinate.",
        "  int num_mass_blocks;",
        "  const int* mass_block_start;         // num_mass_blocks + 1",
        "  const int* mass_block_coordinates;   // n",
        "  /// M(q) = d2E/dqd2, block by block: each block's n_k x n_k entries row-major, one block",
        "  /// after the other (sum n_k^2 <= n^2 values).",
        "  void (*massMatrix)(const double* q, const Trigonometry& T, const PaperSymbols& p, double* M);",
        "  /// c(q, qd) = (d/dq dE/dqd) qd - dE/dq, so that M qdd + c = Q.",
        "  void (*velocityTerms)(const double* q, const double* qd, const Trigonometry& T, const PaperSymbols& p,",
        "                        double* c);",
        "  /// Deflection g_e(q, u) of every element (kNumElements).",
        "  void (*deflections)(const double* q, const double* u, const Trigonometry& T, const PaperSymbols& p,",
        "                      double* g);",
        "  /// Its rate gdot_e = dg_e/dq qd + dg_e/du ud, and the explicit rate from the inputs alone,",
        "  /// g_input_rate_e = dg_e/du ud (the Jacobian's non-zeros only; J is never stored).",
        "  void (*deflectionRates)(const double* q, const double* qd, const double* ud, const Trigonometry& T,",
        "                          const PaperSymbols& p, double* gdot, double* g_input_rate);",
        "  /// The generalized forces of element forces F_e acting along their deflections:",
        "  /// Q = -sum_e F_e dg_e/dq (n).",
        "  void (*elementForces)(const double* q, const Trigonometry& T, const PaperSymbols& p, const double* F,",
        "                        double* Q);",
        "  /// Car-body points (T5000): position and acceleration J qdd + (dJ/dt) qd.",
        "  void (*carbodyPoints)(const double* q, const double* qd, const double* qdd, const Trigonometry& T,",
        "                        const PaperSymbols& p, double* position, double* acceleration);",
        "};",
        "",
        "/// The paper's energies (App. A), PaperEquations.cpp.",
        "extern const Equations kPaperEquations;",
        "/// The paper's plus the second-order terms of the exact kinematics, CorrectedEquations.cpp",
        "/// (docs/crosscheck.md).",
        "extern const Equations kCorrectedEquations;",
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


def generate_corrections_markdown(element_list, kinematic_corrections):
    out = ["# Corrections of the closed-form model (corrected variant)", "",
           "Generated by `tools/derive_closedform.py`; do not edit. The `corrected` variant of the",
           "closed-form model (`--closedform-variant corrected`) adds to each deflection g_e of the",
           "paper's energies ([derived-equations.md](derived-equations.md)) the term Delta g_e below:",
           "the difference between the exact deflection of the Simbody element",
           "(`src/simbody/forces/`) and the paper's, expanded to second order in the rotation angles",
           "with the translations kept exact. The bolster CGs in the kinetic energy get the same",
           "treatment. [crosscheck.md](crosscheck.md) names the terms, says where they come from and",
           "sizes them. Coordinates are the paper's (q1..q27, docs/model.md); z's are measured from",
           "the free lengths, hc is the car-body CG height above the rail at the free length.", "",
           "## Element deflections", "",
           "| element | paper | Delta g_e |", "|---|---|---|"]
    for name, sym, g, term, delta in element_list:
        out.append("| %s | %s (%s) | `%s` |" % (name, sym, term, delta if delta != 0 else "0"))
    out += ["", "## Bolster CG positions in the kinetic energy", "",
            "The paper moves each bolster laterally with the car body's center-plate point",
            "(x2 = x1 - r1 sin psi1 - d1 sin alpha1) and not at all longitudinally; in Simbody its",
            "CG hangs r2 below its own plate point, which slides along the car's vertical.", "",
            "| coordinate | Delta |", "|---|---|"]
    for name, d in kinematic_corrections:
        out.append("| %s | `%s` |" % (name, d))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="fail if the committed files are stale")
    args = ap.parse_args()
    M, c, c_gen, elements, points = derive(E, KE_COMPONENTS, ELEMENTS, POINTS)
    corrected = corrected_elements()
    E_c, kin_corr, components_c = corrected_kinetic_energy()
    Mc, cc, cc_gen, elements_c, points_c = derive(E_c, components_c, [(n_, s_, g_, t_) for n_, s_, g_, t_, _ in corrected],
                                          corrected_points())
    files = {
        CPP_OUT: generate_cpp(M, c_gen, elements, points, "paper"),
        CPP_OUT.replace("PaperEquations.cpp", "CorrectedEquations.cpp"):
            generate_cpp(Mc, cc_gen, elements_c, points_c, "corrected"),
        CPP_OUT.replace(".cpp", ".h"): generate_header(elements, points),
        MD_OUT: generate_markdown(M, c, elements),
        MD_OUT.replace("derived-equations.md", "derived-corrections.md"):
            generate_corrections_markdown(corrected, kin_corr),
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
