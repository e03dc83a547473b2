// The vector sines and cosines (core/SinCos.h) against long double: within libmvec's stated
// 4 ulp over the closed form's angles and beyond, the same value for an angle wherever it sits
// in the array and whatever the count (the padded tail uses the same function).
#include "core/SinCos.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace railcar {
namespace {

/// |a - exact| in units of the spacing of doubles just below |exact| (the finer of its two ulps).
double ulps(double a, long double exact) {
  const double r = static_cast<double>(exact);
  const double spacing = std::fabs(r) - std::nextafter(std::fabs(r), 0.0);
  return static_cast<double>(std::fabs(static_cast<long double>(a) - exact) / spacing);
}

/// The widths this machine can run: 1, and 2 and 4 where available.
std::vector<int> widths() {
  std::vector<int> w{1};
  if (sinCosWidth() >= 2) w.push_back(2);
  if (sinCosWidth() == 4) w.push_back(4);
  return w;
}

TEST(SinCos, WithinFourUlpOfTheExactValues) {
  std::mt19937_64 random(16);
  for (const int width : widths())
    for (const double range : {1e-6, 1e-2, 0.1, 1.0, 4.0}) {
      std::uniform_real_distribution<double> angle(-range, range);
      std::vector<double> x(15), s(15), c(15);
      double worst = 0.0;
      for (int trial = 0; trial < 1000; ++trial) {
        for (double& v : x) v = angle(random);
        sinCosWithWidth(width, x.data(), 15, s.data(), c.data());
        for (int i = 0; i < 15; ++i) {
          worst = std::fmax(worst, ulps(s[i], sinl(static_cast<long double>(x[i]))));
          worst = std::fmax(worst, ulps(c[i], cosl(static_cast<long double>(x[i]))));
        }
      }
      EXPECT_LE(worst, 4.0) << "width " << width << ", |x| <= " << range;
    }
  double s0, c0;
  const double zero = 0.0;
  sinCos(&zero, 1, &s0, &c0);
  EXPECT_EQ(s0, 0.0);
  EXPECT_EQ(c0, 1.0);
}

TEST(SinCos, AnAnglesValueDoesNotDependOnTheCountOrItsPlace) {
  std::vector<double> x(17);
  for (int i = 0; i < 17; ++i) x[i] = 0.01 * (i - 8) + 1e-4 * i * i;
  for (const int width : widths()) {
    std::vector<double> s_all(17), c_all(17);
    sinCosWithWidth(width, x.data(), 17, s_all.data(), c_all.data());
    for (int n = 1; n <= 17; ++n)
      for (int start = 0; start + n <= 17; start += 3) {
        std::vector<double> s(n), c(n);
        sinCosWithWidth(width, x.data() + start, n, s.data(), c.data());
        for (int i = 0; i < n; ++i) {
          EXPECT_EQ(s[i], s_all[start + i]) << "width " << width << " n " << n << " start " << start << " i " << i;
          EXPECT_EQ(c[i], c_all[start + i]) << "width " << width << " n " << n << " start " << start << " i " << i;
        }
      }
  }
  // sinCos is the widest this CPU has
  std::vector<double> s(17), c(17), s_w(17), c_w(17);
  sinCos(x.data(), 17, s.data(), c.data());
  sinCosWithWidth(sinCosWidth(), x.data(), 17, s_w.data(), c_w.data());
  EXPECT_EQ(s, s_w);
  EXPECT_EQ(c, c_w);
  EXPECT_THROW(sinCosWithWidth(3, x.data(), 1, s.data(), c.data()), std::invalid_argument);
}

}  // namespace
}  // namespace railcar
