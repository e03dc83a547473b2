#include "analysis/SustainedLevel.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/NumberText.h"
#include "output/Summary.h"

namespace railcar::analysis {

namespace {

/// The longest interval where x <= v (zero-length intervals count as 0), and where it is.
double longestBelow(const std::vector<double>& t, const std::vector<double>& x, double v, Interval* where) {
  double best = -1.0;
  for (const Interval& i : intervalsBelow(t, x, v))
    if (i.duration_s() > best) {
      best = i.duration_s();
      if (where) *where = i;
    }
  return best;
}

}  // namespace

SustainedLevel sustainedMinimum(const std::vector<double>& t, const std::vector<double>& x, double window_s) {
  RAILCAR_CHECK(t.size() == x.size(), "sustained level", "time and signal differ in length");
  RAILCAR_CHECK(t.size() >= 2, "sustained level", "the signal needs at least two samples");
  RAILCAR_CHECK(std::isfinite(window_s) && window_s >= 0.0, "sustained level",
                "the window must be finite and >= 0 s");
  const double record = t.back() - t.front();
  if (window_s > record)
    throw Error("sustained level: the window (" + roundTripText(window_s) + " s) is longer than the record (" +
                roundTripText(record) + " s)");
  const auto [mn, mx] = std::minmax_element(x.begin(), x.end());
  SustainedLevel out;
  Interval where;
  if (longestBelow(t, x, *mn, &where) >= window_s) {   // a plateau at the minimum lasts the window
    out.value = *mn;
  } else {
    double lo = *mn, hi = *mx;                          // infeasible, feasible (the whole record)
    const double tol = 1e-12 * std::max(1.0, std::fabs(hi - lo));
    for (int k = 0; k < 200 && hi - lo > tol; ++k) {
      const double mid = 0.5 * (lo + hi);
      (longestBelow(t, x, mid, nullptr) >= window_s ? hi : lo) = mid;
    }
    out.value = hi;
    longestBelow(t, x, hi, &where);
  }
  out.start_s = where.start_s;
  out.end_s = where.end_s;
  return out;
}

SustainedLevel sustainedMaximum(const std::vector<double>& t, const std::vector<double>& x, double window_s) {
  std::vector<double> negated(x.size());
  std::transform(x.begin(), x.end(), negated.begin(), [](double v) { return -v; });
  SustainedLevel out = sustainedMinimum(t, negated, window_s);
  out.value = -out.value;
  return out;
}

}  // namespace railcar::analysis
