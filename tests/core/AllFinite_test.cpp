#include "core/AllFinite.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace railcar {
namespace {

TEST(AllFinite, OneNonFiniteValueAnywhereIsFound) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double big = std::numeric_limits<double>::max(), tiny = std::numeric_limits<double>::denorm_min();
  std::vector<double> x = {1.0, -big, big, tiny, -0.0, 3.5, 0.0};
  EXPECT_TRUE(allFinite(x.data(), x.size()));   // the extremes of the finite range sum to 0
  EXPECT_TRUE(allFinite(x.data(), 0));
  for (double bad : {inf, -inf, nan}) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::vector<double> y = x;
      y[i] = bad;
      EXPECT_FALSE(allFinite(y.data(), y.size())) << bad << " at " << i;
    }
  }
  std::vector<double> both = {inf, -inf};   // inf - inf would be NaN; 0 x inf already is
  EXPECT_FALSE(allFinite(both.data(), both.size()));
}

}  // namespace
}  // namespace railcar
