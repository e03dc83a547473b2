#!/usr/bin/env python3
"""Generator of the exact compiled engine's body kinematics (issue 16 section 3,
docs/compiled.md): src/compiled/generated/BodyKinematics.{h,cpp}.

The Simbody model's mobilizer chain (src/simbody/SimbodyModel.h) written in the paper's
coordinates q1..q27, exactly (no truncation): for each of the six bodies its CG position and
rotation in Simbody's ground frame, the Jacobians of its CG velocity and angular velocity with
respect to the rates of the coordinates it depends on (v = Jv qd, w = Jw qd), and the velocity
product terms of its accelerations, Jv' qd and Jw' qd (the accelerations at qdd = 0). The
engine (src/compiled/CompiledModel.cpp) builds the mass matrix, the inertial velocity terms and
the generalized forces of the element laws from these (Q = Jv^T f + Jw^T tau per body), so
the equations of motion are exactly Simbody's, in the paper's coordinates.

The chain's kinematics are those tools/derive_closedform.py builds for its `corrected`
variant (imported unchanged: the car body's Z-Y-X rotation, the frame A the bolsters hang
from, each bolster's slide along A's vertical at the car's plate point, the Gimbal X-Y-Z
rotations of bolsters and trucks); that script truncates them at second order, this one
keeps them exact. Every output expression goes through one common-subexpression elimination.

Usage: tools/derive_compiled.py [--check]   (--check: exit 1 if the committed files differ)
"""
import os
import sys

import sympy as sp
from sympy.printing.c import C99CodePrinter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import derive_closedform as dc  # noqa: E402  (its kinematics, unchanged)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT_DIR = os.path.join(ROOT, "src", "compiled", "generated")
H_OUT = os.path.join(OUT_DIR, "BodyKinematics.h")
CPP_OUT = os.path.join(OUT_DIR, "BodyKinematics.cpp")

q, qd = dc.q, dc.qd
Qn = dc.Q_NAMES
idx = {n: i for i, n in enumerate(Qn)}
S, C = sp.sin, sp.cos
ex, ey, ez = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1])

# geometry the chain needs (fields of compiled::generated::Geometry)
GEOMETRY = ["hc", "r1", "r2", "r3", "d1", "R", "fx", "fy", "fz"]
G = {n: dc.P[n] for n in GEOMETRY}


def Q(name):
    return q[idx[name]]


def QD(name):
    return qd[idx[name]]


def xyz_angular_velocity(psi, phi, alpha):
    """Angular velocity (ground) of the Gimbal's body-fixed X-Y-Z rotation of (phi, -psi, -alpha)."""
    return (ex * QD(phi) + dc.Rx(Q(phi)) * ey * (-QD(psi))
            + dc.Rx(Q(phi)) * dc.Ry(-Q(psi)) * ez * (-QD(alpha)))


def bodies():
    """(name, coordinate names, CG position, rotation, angular velocity) of the six bodies."""
    # car body: Z-Y-X (yaw -alpha1, roll -psi1, pitch phi1)
    w_car = (ez * (-QD("alpha1")) + dc.Rz(-Q("alpha1")) * ey * (-QD("psi1"))
             + dc.Rz(-Q("alpha1")) * dc.Ry(-Q("psi1")) * ex * QD("phi1"))
    out = [("carbody", ["x1", "y1", "z1", "psi1", "phi1", "alpha1"], dc.CG_C, dc.R_C, w_car)]
    for i, end in enumerate(["front", "rear"]):
        n = "2" if i == 0 else "3"
        R_B, cg = dc.bolster_body(i)
        own = ["z" + n, "psi" + n, "phi" + n, "alpha" + n]
        out.append(("bolster_" + end, ["x1", "y1", "z1", "psi1", "alpha1"] + own, cg, R_B,
                    xyz_angular_velocity("psi" + n, "phi" + n, "alpha" + n)))
    for i, end in enumerate(["front", "rear"]):
        n = "4" if i == 0 else "5"
        R_T, cg = dc.truck_body(i)
        out.append(("truck_" + end, ["x" + n, "z" + n, "psi" + n, "phi" + n, "alpha" + n], cg, R_T,
                    xyz_angular_velocity("psi" + n, "phi" + n, "alpha" + n)))
    out.append(("freight", ["x6", "y6", "z6"], dc.FREIGHT_ORIGIN, sp.eye(3), sp.zeros(3, 1)))
    return out


MAXC = 9   # most coordinates of one body (a bolster: the car's five and its own four)


def body_assignments(k, name, coords, p, R, w):
    qs = [Q(c) for c in coords]
    qds = [QD(c) for c in coords]
    qdv = sp.Matrix(qds)
    Jv = p.jacobian(qs)
    Jw = w.jacobian(qds)
    # w must be linear in the rates: w = Jw qd exactly
    assert sp.simplify(Jw * qdv - w) == sp.zeros(3, 1), name
    av0 = (Jv * qdv).jacobian(qs) * qdv   # d/dt(Jv) qd
    aw0 = w.jacobian(qs) * qdv            # d/dt(Jw) qd
    a = []
    pre = "b[%d]." % k
    for r in range(3):
        a.append((pre + "p[%d]" % r, p[r]))
    for r in range(3):
        for c in range(3):
            a.append((pre + "R[%d]" % (3 * r + c), R[r, c]))
    for r in range(3):
        for c in range(len(coords)):
            a.append((pre + "Jv[%d]" % (MAXC * r + c), Jv[r, c]))
            a.append((pre + "Jw[%d]" % (MAXC * r + c), Jw[r, c]))
    for r in range(3):
        a.append((pre + "av0[%d]" % r, av0[r]))
        a.append((pre + "aw0[%d]" % r, aw0[r]))
    return a


class Printer(C99CodePrinter):
    """C++ with products for small integer powers and std:: trigonometry."""

    def _print_Pow(self, e):
        b, x = e.base, e.exp
        if x.is_Integer and 2 <= int(x) <= 4:
            s = "(%s)" % self._print(b)
            return "(%s)" % "*".join([s] * int(x))
        if x.is_Integer and -4 <= int(x) <= -1:
            s = "(%s)" % self._print(b)
            return "(1.0/(%s))" % "*".join([s] * -int(x))
        return super()._print_Pow(e)

    def _print_Function(self, e):
        s = super()._print_Function(e)
        return s.replace("sin(", "std::sin(").replace("cos(", "std::cos(").replace("tan(", "std::tan(")


PR = Printer()


def cxx(e):
    s = PR.doprint(e)
    return s.replace("std::std::", "std::")


def generate():
    bs = bodies()
    assigns = []
    for k, (name, coords, p, R, w) in enumerate(bs):
        assigns += body_assignments(k, name, coords, p, R, w)
    exprs = [e for _, e in assigns]
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), optimizations="basic")
    # structural non-zeros of the Jacobians (an entry is zero for every state iff its expression is 0)
    nonzero = [{"jv": [False] * (3 * MAXC), "jw": [False] * (3 * MAXC)} for _ in bs]
    for (lhs, e) in assigns:
        k = int(lhs[2:lhs.index("]")])
        for J, tag in (("jv", ".Jv["), ("jw", ".Jw[")):
            if tag in lhs:
                nonzero[k][J][int(lhs[lhs.index(tag) + 4:-1])] = e != 0
    used = set()
    for _, e in repl:
        used |= e.free_symbols
    for e in reduced:
        used |= e.free_symbols if hasattr(e, "free_symbols") else set()

    h = []
    h.append("#pragma once")
    h.append("// GENERATED by tools/derive_compiled.py. Do not edit: change the generator and rerun it")
    h.append("// (a test checks that this file is up to date).")
    h.append("// The exact kinematics of the Simbody model's six bodies in the paper's coordinates")
    h.append("// (docs/compiled.md): CG position p and rotation R (ground from body, row-major) in")
    h.append("// Simbody's ground frame (X right, Y forward, Z up), the Jacobians of the CG velocity and")
    h.append("// of the angular velocity over the body's coordinates (v = Jv qd, w = Jw qd; 3 x %d," % MAXC)
    h.append("// row-major, columns beyond the body's coordinates unused) and the velocity product terms")
    h.append("// av0 = Jv' qd, aw0 = Jw' qd (the accelerations at qdd = 0).")
    h.append("namespace railcar::compiled::generated {")
    h.append("")
    h.append("inline constexpr int kNumCoordinates = %d;" % len(q))
    h.append("inline constexpr int kNumBodies = %d;" % len(bs))
    h.append("inline constexpr int kMaxBodyCoordinates = %d;" % MAXC)
    h.append("")
    h.append("/// The bodies, in the order of bodyKinematics()'s output.")
    h.append("inline constexpr const char* kBodyNames[kNumBodies] = {%s};" %
             ", ".join('"%s"' % b[0] for b in bs))
    h.append("/// The number of coordinates each body depends on, and their indices (paper order q1..q27).")
    h.append("inline constexpr int kBodyNumCoordinates[kNumBodies] = {%s};" %
             ", ".join(str(len(b[1])) for b in bs))
    h.append("/// The entries of Jv and Jw that are not zero for every state (row-major 3 x %d, as")
    h.append("/// BodyKinematics): the engine's projections skip the others at compile time.")
    for nm, J in (("Jv", "jv"), ("Jw", "jw")):
        h.append("inline constexpr bool k%sNonZero[kNumBodies][3 * kMaxBodyCoordinates] = {" % nm)
        h.append("    " + ",\n    ".join(
            "{%s}" % ", ".join("1" if nonzero[k][J][e] else "0" for e in range(3 * MAXC))
            for k in range(len(bs))) + "};")
    rows = []
    for b in bs:
        ids = [str(idx[c]) for c in b[1]] + ["-1"] * (MAXC - len(b[1]))
        rows.append("{%s}" % ", ".join(ids))
    h.append("inline constexpr int kBodyCoordinates[kNumBodies][kMaxBodyCoordinates] = {")
    h.append("    " + ",\n    ".join(rows) + "};")
    h.append("")
    h.append("/// The free-length geometry the chain needs (in; docs/simbody.md \"Bodies and mobilizers\").")
    h.append("struct Geometry {")
    comments = {"hc": "car-body CG above the rail top", "r1": "car-body CG above its center plates",
                "r2": "front bolster's center plate above its CG", "r3": "rear bolster's",
                "d1": "truck centers from the car-body CG", "R": "truck CG above the rail top",
                "fx": "freight attachment on the car body, paper lateral",
                "fy": "... longitudinal", "fz": "... vertical"}
    for n in GEOMETRY:
        h.append("  double %s = 0.0;   // %s" % (n, comments[n]))
    h.append("};")
    h.append("")
    h.append("struct BodyKinematics {")
    h.append("  double p[3];")
    h.append("  double R[9];")
    h.append("  double Jv[3 * kMaxBodyCoordinates];")
    h.append("  double Jw[3 * kMaxBodyCoordinates];")
    h.append("  double av0[3];")
    h.append("  double aw0[3];")
    h.append("};")
    h.append("")
    h.append("/// The six bodies at (q, qd), paper coordinates and rates. The entries of Jv and Jw that are")
    h.append("/// zero for every state (kJvNonZero, kJwNonZero false) are not written: read only the others.")
    h.append("void bodyKinematics(const double* q, const double* qd, const Geometry& g, BodyKinematics* b);")
    h.append("")
    h.append("}  // namespace railcar::compiled::generated")
    h.append("")

    c = []
    c.append("// GENERATED by tools/derive_compiled.py. Do not edit: change the generator and rerun it")
    c.append("// (a test checks that this file is up to date).")
    c.append('#include "compiled/generated/BodyKinematics.h"')
    c.append("")
    c.append("#include <cmath>")
    c.append("")
    c.append("namespace railcar::compiled::generated {")
    c.append("")
    c.append("void bodyKinematics(const double* q, const double* qd, const Geometry& g, BodyKinematics* b) {")
    for i, n in enumerate(Qn):
        if q[i] in used:
            c.append("  const double %s = q[%d];" % (n, i))
        if qd[i] in used:
            c.append("  const double d%s = qd[%d];" % (n, i))
    for n in GEOMETRY:
        if G[n] in used:
            c.append("  const double %s = g.%s;" % (n, n))
    for s_, e in repl:
        c.append("  const double %s = %s;" % (s_, cxx(e)))
    for (lhs, _), r in zip(assigns, reduced):
        if r != 0 or (".Jv[" not in lhs and ".Jw[" not in lhs):
            c.append("  %s = %s;" % (lhs, cxx(r)))
    c.append("}")
    c.append("")
    c.append("}  // namespace railcar::compiled::generated")
    c.append("")
    return "\n".join(h), "\n".join(c)


def main():
    check = "--check" in sys.argv[1:]
    h, c = generate()
    if check:
        ok = True
        for path, text in ((H_OUT, h), (CPP_OUT, c)):
            try:
                with open(path) as f:
                    if f.read() != text:
                        print("out of date: " + path)
                        ok = False
            except FileNotFoundError:
                print("missing: " + path)
                ok = False
        sys.exit(0 if ok else 1)
    os.makedirs(OUT_DIR, exist_ok=True)
    for path, text in ((H_OUT, h), (CPP_OUT, c)):
        with open(path, "w") as f:
            f.write(text)
        print("wrote " + os.path.relpath(path, ROOT))


if __name__ == "__main__":
    main()
