#include "core/SinCos.h"

#include <cmath>
#include <stdexcept>
#include <string>

#if defined(__x86_64__) && defined(__GLIBC__)
#include <immintrin.h>
#define RAILCAR_LIBMVEC 1
#endif

namespace railcar {

namespace {

void sinCos1(const double* x, int n, double* s, double* c) {
  for (int i = 0; i < n; ++i) {
    s[i] = std::sin(x[i]);
    c[i] = std::cos(x[i]);
  }
}

[[noreturn]] void noSuchWidth(int width) {
  throw std::invalid_argument("sinCosWithWidth: width " + std::to_string(width) +
                              " is not available here (1, 2 with libmvec, 4 with libmvec and AVX2)");
}

}  // namespace

#ifdef RAILCAR_LIBMVEC

// libmvec's entry points in the x86-64 vector function ABI (glibc's <bits/math-vector.h>
// declares them only under -ffast-math): 'b' SSE, 2 doubles per register; 'd' AVX2, 4.
extern "C" __m128d _ZGVbN2v_sin(__m128d x);
extern "C" __m128d _ZGVbN2v_cos(__m128d x);

namespace {

void sinCos2(const double* x, int n, double* s, double* c) {
  int i = 0;
  for (; i + 2 <= n; i += 2) {
    const __m128d v = _mm_loadu_pd(x + i);
    _mm_storeu_pd(s + i, _ZGVbN2v_sin(v));
    _mm_storeu_pd(c + i, _ZGVbN2v_cos(v));
  }
  if (i < n) {   // the last angle, padded: the same function as the others
    const __m128d v = _mm_set_pd(0.0, x[i]);
    s[i] = _mm_cvtsd_f64(_ZGVbN2v_sin(v));
    c[i] = _mm_cvtsd_f64(_ZGVbN2v_cos(v));
  }
}

#pragma GCC push_options
#pragma GCC target("avx2")
extern "C" __m256d _ZGVdN4v_sin(__m256d x);
extern "C" __m256d _ZGVdN4v_cos(__m256d x);

void sinCos4(const double* x, int n, double* s, double* c) {
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m256d v = _mm256_loadu_pd(x + i);
    _mm256_storeu_pd(s + i, _ZGVdN4v_sin(v));
    _mm256_storeu_pd(c + i, _ZGVdN4v_cos(v));
  }
  if (i < n) {   // the last 1 to 3 angles, padded
    alignas(32) double xp[4] = {0.0, 0.0, 0.0, 0.0}, sp[4], cp[4];
    for (int j = i; j < n; ++j) xp[j - i] = x[j];
    const __m256d v = _mm256_load_pd(xp);
    _mm256_store_pd(sp, _ZGVdN4v_sin(v));
    _mm256_store_pd(cp, _ZGVdN4v_cos(v));
    for (int j = i; j < n; ++j) {
      s[j] = sp[j - i];
      c[j] = cp[j - i];
    }
  }
}
#pragma GCC pop_options

const bool kAvx2 = __builtin_cpu_supports("avx2");

}  // namespace

void sinCos(const double* x, int n, double* s, double* c) {
  if (kAvx2)
    sinCos4(x, n, s, c);
  else
    sinCos2(x, n, s, c);
}

int sinCosWidth() { return kAvx2 ? 4 : 2; }

void sinCosWithWidth(int width, const double* x, int n, double* s, double* c) {
  if (width == 1)
    sinCos1(x, n, s, c);
  else if (width == 2)
    sinCos2(x, n, s, c);
  else if (width == 4 && kAvx2)
    sinCos4(x, n, s, c);
  else
    noSuchWidth(width);
}

#else

void sinCos(const double* x, int n, double* s, double* c) { sinCos1(x, n, s, c); }

int sinCosWidth() { return 1; }

void sinCosWithWidth(int width, const double* x, int n, double* s, double* c) {
  if (width != 1) noSuchWidth(width);
  sinCos1(x, n, s, c);
}

#endif

}  // namespace railcar
