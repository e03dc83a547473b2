#include "analysis/Compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/Error.h"
#include "core/NumberText.h"

namespace railcar::analysis {

namespace {
std::string number(double x) { return roundTripText(x); }
}  // namespace

Comparison compareSeries(const TimeSeries& a, const TimeSeries& b, const std::string& label_a,
                         const std::string& label_b) {
  if (a.size() != b.size())
    throw Error("compare: the runs have " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                " samples; they must share the output times");
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::fabs(a.time()[i] - b.time()[i]) > 1e-9)
      throw Error("compare: sample " + std::to_string(i) + " is at t = " + number(a.time()[i]) + " s in " +
                  label_a + " but at t = " + number(b.time()[i]) + " s in " + label_b);
  Comparison c{label_a, label_b, {}};
  for (const std::string& name : a.channelNames()) {
    if (!b.has(name)) continue;
    const auto& x = a.column(name);
    const auto& y = b.column(name);
    ChannelDifference d;
    d.channel = name;
    double lo = x.empty() ? 0.0 : x[0], hi = lo, lo_b = y.empty() ? 0.0 : y[0], hi_b = lo_b;
    double scale = 0.0, sum2 = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double diff = y[i] - x[i];
      if (std::fabs(diff) > d.max_abs_diff) {
        d.max_abs_diff = std::fabs(diff);
        d.time_of_max_diff_s = a.time()[i];
      }
      sum2 += diff * diff;
      lo = std::min(lo, x[i]);
      hi = std::max(hi, x[i]);
      lo_b = std::min(lo_b, y[i]);
      hi_b = std::max(hi_b, y[i]);
      scale = std::max({scale, std::fabs(x[i]), std::fabs(y[i])});
    }
    d.rms_diff = x.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(x.size()));
    d.peak_to_peak = hi - lo;
    // normalize by the larger of the two runs' peak-to-peak (a switch that closes in one run
    // only scores 1, not 1/0); a channel that moves in neither (e.g. roll in a symmetric
    // bounce run) is normalized by its magnitude instead, so 0/0 never occurs
    const double norm = std::max({d.peak_to_peak, hi_b - lo_b, 1e-6 * scale});
    d.max_abs_diff_over_pp = norm > 0.0 ? d.max_abs_diff / norm : 0.0;
    d.rms_diff_over_pp = norm > 0.0 ? d.rms_diff / norm : 0.0;
    if (d.max_abs_diff == 0.0) d.max_abs_diff_over_pp = d.rms_diff_over_pp = 0.0;
    c.channels.push_back(d);
  }
  std::stable_sort(c.channels.begin(), c.channels.end(), [](const auto& p, const auto& q) {
    return p.max_abs_diff_over_pp > q.max_abs_diff_over_pp;
  });
  return c;
}

nlohmann::json comparisonJson(const Comparison& c) {
  nlohmann::json channels = nlohmann::json::object(), ranking = nlohmann::json::array();
  for (const auto& d : c.channels) {
    channels[d.channel] = {{"max_abs_diff", d.max_abs_diff},
                           {"rms_diff", d.rms_diff},
                           {"max_abs_diff_over_pp", d.max_abs_diff_over_pp},
                           {"rms_diff_over_pp", d.rms_diff_over_pp},
                           {"time_of_max_diff_s", d.time_of_max_diff_s},
                           {"peak_to_peak", d.peak_to_peak}};
    ranking.push_back(d.channel);
  }
  return {{"reference", c.reference}, {"other", c.other}, {"channels", channels}, {"ranking", ranking}};
}

std::string comparisonCsv(const Comparison& c) {
  std::ostringstream out;
  out << "channel,max_abs_diff,rms_diff,peak_to_peak,max_abs_diff_over_pp,rms_diff_over_pp,time_of_max_diff_s\n";
  for (const auto& d : c.channels)
    out << d.channel << ',' << number(d.max_abs_diff) << ',' << number(d.rms_diff) << ','
        << number(d.peak_to_peak) << ',' << number(d.max_abs_diff_over_pp) << ','
        << number(d.rms_diff_over_pp) << ',' << number(d.time_of_max_diff_s) << '\n';
  return out.str();
}

std::string formatComparisonTable(const Comparison& c, std::size_t top) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-38s %12s %10s %10s %9s\n", "channel", "max |diff|", "max/pp",
                "rms/pp", "at t, s");
  out << c.other << " against " << c.reference << " (ranked by max |diff| / peak-to-peak)\n" << line;
  for (std::size_t i = 0; i < c.channels.size() && i < top; ++i) {
    const auto& d = c.channels[i];
    std::snprintf(line, sizeof line, "%-38s %12.4g %10.3g %10.3g %9.3f\n", d.channel.c_str(), d.max_abs_diff,
                  d.max_abs_diff_over_pp, d.rms_diff_over_pp, d.time_of_max_diff_s);
    out << line;
  }
  return out.str();
}

}  // namespace railcar::analysis
