#pragma once
// Sines and cosines of many angles at once, from glibc's vector math library (libmvec, linked
// with libm): a well-kept implementation that evaluates 2 or 4 angles per call, for the closed
// form's table of the 15 angles of q (issue 16: it was a fifth of an evaluation with one scalar
// sincos per angle).
//
// Accuracy: glibc documents libmvec's functions to within 4 ulp; measured over |x| <= 0.1 rad
// (the model's angles are below 0.05) against long double: sin 0.8 ulp, cos 3.5 ulp at most,
// std::sin/std::cos 0.5 ulp (docs/performance.md, issue 16 fourth pass; tests/core/SinCos_test.cpp
// checks every width this CPU has, through sinCosWithWidth). Width: 4 angles per call (AVX2)
// where the CPU has AVX2, else 2 (SSE2, the baseline x86-64 the build targets);
// the choice is made once per process, so a run's results do not depend on n or on where an
// angle sits in x, but may differ in the last bits from one CPU to another (as libm's own
// scalar functions do, which also pick an implementation by CPU). Elsewhere than x86-64 glibc:
// std::sin and std::cos.
namespace railcar {

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n (radians); x may not overlap s or c.
void sinCos(const double* x, int n, double* s, double* c);

/// The number of angles evaluated per call on this CPU (4, 2, or 1 without libmvec).
int sinCosWidth();

/// sinCos with a given width, for the tests: 1 (std::sin, std::cos), 2 (libmvec SSE2), or 4 (libmvec
/// AVX2, only where sinCosWidth() is 4); another width, or one this CPU or build lacks, throws
/// std::invalid_argument.
void sinCosWithWidth(int width, const double* x, int n, double* s, double* c);

}  // namespace railcar
