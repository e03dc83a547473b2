#include "output/Summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

#include "core/Error.h"
#include "output/SummaryKeys.h"
#include "output/ExtremumRefinement.h"
#include "output/WindowPeakToPeak.h"

namespace railcar {
namespace {

using nlohmann::json;

void checkInputs(const std::vector<double>& t, const std::vector<double>& x, const char* who) {
  RAILCAR_CHECK(t.size() == x.size(), who,
                "time has " + std::to_string(t.size()) + " samples but the signal has " +
                    std::to_string(x.size()));
}

void checkHysteresis(double h) {
  RAILCAR_CHECK(std::isfinite(h) && h >= 0.0, "turningPoints",
                "hysteresis must be finite and >= 0, got " + std::to_string(h));
}

/// The detector's full state at the end of the record.
struct Detection {
  std::vector<TurningPoint> points;  // confirmed turning points
  int direction = 0;                 // 0: not yet moved by > h; +1 rising; -1 falling
  std::size_t candidate = 0;         // running extreme since the last turning point (direction != 0)
  std::size_t imin = 0, imax = 0;    // running min/max while direction == 0
};

Detection detect(const std::vector<double>& t, const std::vector<double>& x, double h) {
  Detection d;
  const std::size_t n = x.size();
  if (n == 0) return d;
  auto confirm = [&](std::size_t i, bool peak) { d.points.push_back({i, t[i], x[i], peak}); };
  for (std::size_t i = 1; i < n; ++i) {
    if (d.direction == 0) {
      if (x[i] > x[d.imax]) d.imax = i;
      if (x[i] < x[d.imin]) d.imin = i;
      if (x[i] - x[d.imin] > h) {
        confirm(d.imin, false);
        d.direction = +1;
        d.candidate = i;
      } else if (x[d.imax] - x[i] > h) {
        confirm(d.imax, true);
        d.direction = -1;
        d.candidate = i;
      }
    } else if (d.direction > 0) {  // rising: candidate is a peak
      if (x[i] > x[d.candidate]) {
        d.candidate = i;
      } else if (x[d.candidate] - x[i] > h) {
        confirm(d.candidate, true);
        d.direction = -1;
        d.candidate = i;
      }
    } else {  // falling: candidate is a valley
      if (x[i] < x[d.candidate]) {
        d.candidate = i;
      } else if (x[i] - x[d.candidate] > h) {
        confirm(d.candidate, false);
        d.direction = +1;
        d.candidate = i;
      }
    }
  }
  return d;
}

double maxOf(const std::vector<double>& x) { return *std::max_element(x.begin(), x.end()); }
double maxAbsOf(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m = std::max(m, std::fabs(v));
  return m;
}

json timeOrNull(const std::vector<Interval>& intervals) {
  if (intervals.empty()) return nullptr;
  return intervals.front().start_s;
}

void requireFinite(const json& j, const std::string& where) {
  if (j.is_number_float()) {
    RAILCAR_CHECK(std::isfinite(j.get<double>()), "summary", where + " is not finite");
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) requireFinite(j[i], where + "[" + std::to_string(i) + "]");
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) requireFinite(it.value(), where + "." + it.key());
  }
}

// Spring groups in the order of the paper's listing (DP35..DP80: RF, RR, LF, LR).
const std::vector<std::string>& springGroups() {
  static const std::vector<std::string> g = {"front_right", "rear_right", "front_left", "rear_left"};
  return g;
}

const std::vector<std::string>& wheelChannels() {
  static const std::vector<std::string> w = {
      "wheel_front_lead_left_lb", "wheel_front_lead_right_lb", "wheel_front_trail_left_lb",
      "wheel_front_trail_right_lb", "wheel_rear_lead_left_lb", "wheel_rear_lead_right_lb",
      "wheel_rear_trail_left_lb", "wheel_rear_trail_right_lb"};
  return w;
}

// (summary key stem, channel) of the acceleration peak-to-peak values.
const std::vector<std::pair<std::string, std::string>>& accelerationChannels() {
  static const std::vector<std::pair<std::string, std::string>> a = {
      {"freight_lateral", "freight_lateral_accel_g"},
      {"freight_vertical", "freight_vertical_accel_g"},
      {"freight_longitudinal", "freight_longitudinal_accel_g"},
      {"carbody_cg_lateral", "carbody_cg_lateral_accel_g"},
      {"carbody_cg_vertical", "carbody_cg_vertical_accel_g"}};
  return a;
}

std::string formatNumber(double v) {
  char buf[64];
  if (std::fabs(v) >= 1000.0) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.4g", v);
  }
  return buf;
}

std::string formatValue(const json& v) {
  if (v.is_null()) return "never";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) return formatNumber(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    if (v.empty()) return "none";
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) s += ", ";
      const json& e = v[i];
      if (e.is_array() && e.size() == 2 && e[0].is_number() && e[1].is_number()) {
        s += formatNumber(e[0].get<double>()) + "-" + formatNumber(e[1].get<double>());
      } else {
        s += formatValue(e);
      }
    }
    return s;
  }
  return v.dump();
}

std::string unitFromKey(const std::string& key) {
  auto ends = [&](const std::string& suffix) {
    return key.size() >= suffix.size() &&
           key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends("_deg")) return "deg";
  if (ends("_lb")) return "lb";
  if (ends("_in")) return "in";
  if (ends("_s")) return "s";
  if (ends("_g")) return "g";
  if (ends("_cycles")) return "cycles";
  return "";
}

std::string groupLabel(const std::string& group) {  // "front_right" -> "right front"
  const auto us = group.find('_');
  if (us == std::string::npos) return group;
  return group.substr(us + 1) + " " + group.substr(0, us);
}

}  // namespace

// ---------------------------------------------------------------------------
// Signal processing

double defaultHysteresis(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  const auto mm = std::minmax_element(x.begin(), x.end());
  const double range = *mm.second - *mm.first;
  return std::isfinite(range) ? 0.01 * range : 0.0;
}

std::vector<TurningPoint> turningPoints(const std::vector<double>& t, const std::vector<double>& x,
                                        double hysteresis) {
  checkInputs(t, x, "turningPoints");
  checkHysteresis(hysteresis);
  return detect(t, x, hysteresis).points;
}

std::vector<TurningPoint> turningPoints(const std::vector<double>& t, const std::vector<double>& x) {
  return turningPoints(t, x, defaultHysteresis(x));
}

PeakToPeak maxPeakToPeak(const std::vector<double>& t, const std::vector<double>& x,
                         double hysteresis) {
  checkInputs(t, x, "maxPeakToPeak");
  checkHysteresis(hysteresis);
  PeakToPeak result;
  if (x.empty()) return result;
  Detection d = detect(t, x, hysteresis);
  std::vector<std::size_t> extremes;
  for (const auto& p : d.points) extremes.push_back(p.index);
  if (d.direction != 0) {
    extremes.push_back(d.candidate);  // the final swing, not yet confirmed
  } else if (d.imin != d.imax) {      // never moved by more than the hysteresis
    extremes.push_back(std::min(d.imin, d.imax));
    extremes.push_back(std::max(d.imin, d.imax));
  }
  for (std::size_t k = 1; k < extremes.size(); ++k) {
    const double pp = std::fabs(x[extremes[k]] - x[extremes[k - 1]]);
    if (!result.found || pp > result.value) {
      result.found = true;
      result.value = pp;
      result.time_s = t[extremes[k]];
    }
  }
  return result;
}

PeakToPeak maxPeakToPeak(const std::vector<double>& t, const std::vector<double>& x) {
  return maxPeakToPeak(t, x, defaultHysteresis(x));
}

std::vector<Interval> intervalsBelow(const std::vector<double>& t, const std::vector<double>& x,
                                     double threshold) {
  checkInputs(t, x, "intervalsBelow");
  RAILCAR_CHECK(std::isfinite(threshold), "intervalsBelow", "threshold must be finite");
  std::vector<Interval> out;
  const std::size_t n = x.size();
  if (n == 0) return out;
  // Time where the segment (i-1, i) crosses the threshold.
  auto crossing = [&](std::size_t i) {
    const double x0 = x[i - 1], x1 = x[i];
    const double f = (threshold - x0) / (x1 - x0);  // x0 != x1: one is above, one at/below
    return t[i - 1] + f * (t[i] - t[i - 1]);
  };
  bool below = x[0] <= threshold;
  Interval current;
  if (below) {
    current.start_s = t[0];
    current.open_start = true;
  }
  for (std::size_t i = 1; i < n; ++i) {
    const bool now_below = x[i] <= threshold;
    if (now_below && !below) {
      current = Interval{};
      current.start_s = crossing(i);
    } else if (!now_below && below) {
      current.end_s = crossing(i);
      out.push_back(current);
    }
    below = now_below;
  }
  if (below) {
    current.end_s = t[n - 1];
    current.open_end = true;
    out.push_back(current);
  }
  return out;
}

std::vector<Interval> switchIntervals(const std::vector<double>& t, const std::vector<double>& state) {
  checkInputs(t, state, "switchIntervals");
  std::vector<Interval> out;
  const std::size_t n = state.size();
  bool on = false;
  Interval current;
  for (std::size_t i = 0; i < n; ++i) {
    const bool now_on = state[i] >= 0.5;
    if (now_on && !on) {
      current = Interval{};
      current.start_s = t[i];
      current.open_start = (i == 0);
    } else if (!now_on && on) {
      current.end_s = t[i];
      out.push_back(current);
    }
    on = now_on;
  }
  if (on) {
    current.end_s = t[n - 1];
    current.open_end = true;
    out.push_back(current);
  }
  return out;
}

int responseCycles(const std::vector<double>& t, const std::vector<double>& x, double fraction) {
  checkInputs(t, x, "responseCycles");
  RAILCAR_CHECK(std::isfinite(fraction) && fraction >= 0.0, "responseCycles",
                "fraction must be finite and >= 0");
  if (x.empty()) return 0;
  const auto mm = std::minmax_element(x.begin(), x.end());
  const double range = *mm.second - *mm.first;
  if (!(range > 0.0)) return 0;
  const double level = x.front() + fraction * range;
  int count = 0;
  for (const auto& p : turningPoints(t, x)) {
    if (p.is_peak && p.value > level) ++count;
  }
  return count;
}

// ---------------------------------------------------------------------------
// Summary

namespace {

/// The one table of summary keys and their definitions (written to summary.json
/// "definitions"; docs/outputs.md has the same with the paper's rows).
const std::vector<std::pair<std::string, std::string>>& definitionTable() {
  static const std::vector<std::pair<std::string, std::string>> d = {
      {"max_roll_pp_deg", "largest max - min of carbody_roll_deg within any window of pp_window_s [Table 3 row 1]"},
      {"time_of_max_roll_s", "time at which that largest swing completes (the later of its max and min)"},
      {"max_roll_consecutive_pp_deg", "largest swing between consecutive turning points (1% hysteresis) of carbody_roll_deg"},
      {"max_centerplate_front_lb", "maximum of centerplate_front_lb over the integrator's dense samples, refined between samples"},
      {"max_centerplate_rear_lb", "the same for centerplate_rear_lb"},
      {"first_centerplate_front_separation_s", "first time centerplate_front_lb <= 0 (dense samples, interpolated); null if never"},
      {"first_centerplate_rear_separation_s", "the same for centerplate_rear_lb"},
      {"first_centerplate_separation_s", "the earlier of the front and rear separations"},
      {"centerplate_front_response_cycles", "peaks of the low-passed centerplate_front_lb (count_filter) more than 10% of its range above the static value [Table 4 row I.c]"},
      {"centerplate_rear_response_cycles", "the same for centerplate_rear_lb"},
      {"centerplate_front_response_cycles_unfiltered", "the same count on the unfiltered dense samples (counts the contact ringing)"},
      {"centerplate_rear_response_cycles_unfiltered", "the same for centerplate_rear_lb"},
      {"max_bolster_front_lateral_lb", "maximum of |bolster_front_lateral_lb| (dense, refined)"},
      {"max_wheels_front_left_lb", "maximum of wheels_front_left_lb, two-wheel total (dense, refined)"},
      {"first_wheel_lift_s", "first time wheels_front_left_lb <= 0 (dense samples, interpolated); null if never"},
      {"wheel_lift_durations_s", "durations of the intervals where the low-passed wheels_front_left_lb (count_filter) <= 0"},
      {"wheel_lift_intervals_s", "those intervals, [[start, end], ...]"},
      {"wheel_lift_intervals_unfiltered_s", "the intervals where the unfiltered wheels_front_left_lb <= 0"},
      {"max_wheel_load_lb", "maximum over the eight wheel_*_lb channels (dense, refined)"},
      {"spring_bottoming_events", "per spring group: the intervals where the low-passed spring_<group>_solid switch (count_filter) is >= 0.5: count, onset times, durations [Table 4 row II.a]"},
      {"spring_bottoming_events_unfiltered", "per spring group: the count of engagements of the unfiltered switch"},
      {"interval_between_bottomings_s", "per spring group: differences of consecutive onset times; null if fewer than two [Table 4 row II.b]"},
      {"<accel>_pp_g", "largest max - min of the acceleration channel within any window of pp_window_s"},
      {"<accel>_consecutive_pp_g", "largest swing between consecutive turning points (1% hysteresis) of the acceleration channel"},
      {"time_of_max_<accel>_pp_s", "time at which the largest windowed swing completes"},
  };
  return d;
}

}  // namespace

const std::vector<std::string>& summaryChannels() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"carbody_roll_deg", "centerplate_front_lb", "centerplate_rear_lb",
                                  "bolster_front_lateral_lb", "wheels_front_left_lb"};
    for (const auto& w : wheelChannels()) n.push_back(w);
    for (const auto& g : springGroups()) n.push_back("spring_" + g + "_solid");
    for (const auto& a : accelerationChannels()) n.push_back(a.second);
    return n;
  }();
  return names;
}

nlohmann::json computeSummary(const TimeSeries& series, const SummaryOptions& opt) {
  RAILCAR_CHECK(series.size() > 0, "summary", "the time series has no samples");
  RAILCAR_CHECK(std::isfinite(opt.pp_window_s) && opt.pp_window_s > 0.0, "summary",
                "the peak-to-peak window must be finite and positive");

  const std::vector<double>& t = series.time();
  std::set<std::string> checked;
  auto col = [&](const std::string& name) -> const std::vector<double>& {
    RAILCAR_CHECK(series.has(name), "summary", "the time series has no channel '" + name + "'");
    const std::vector<double>& x = series.column(name);
    if (checked.insert(name).second) {
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i])) {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.10g", t[i]);
          throw Error("summary: channel " + name + " is not finite at t = " + buf + " s");
        }
      }
    }
    return x;
  };
  for (std::size_t i = 0; i < t.size(); ++i) {
    RAILCAR_CHECK(std::isfinite(t[i]), "summary", "time_s is not finite at sample " + std::to_string(i));
  }
  int refined_count = 0;
  auto refined = [&](const std::string& name) {
    RefinedSignal r = refineExtrema(t, col(name));
    refined_count += r.refined;
    return r;
  };
  const bool can_filter = t.size() >= 2 && t.back() > t.front();
  auto filtered = [&](const std::string& name) {
    if (!can_filter) return UniformSignal{t, col(name)};
    return zeroPhaseLowPass(t, col(name), opt.count_filter);
  };
  auto windowPP = [&](const RefinedSignal& r) { return windowedPeakToPeak(r.t, r.x, opt.pp_window_s); };

  json s = json::object();

  // Table 3 rows 1-2: car body roll.
  {
    const RefinedSignal roll = refined("carbody_roll_deg");
    const WindowedPeakToPeak pp = windowPP(roll);
    s["max_roll_pp_deg"] = pp.value;
    s["time_of_max_roll_s"] = pp.value > 0.0 ? json(pp.time_s) : json(nullptr);
    s["max_roll_consecutive_pp_deg"] = maxPeakToPeak(roll.t, roll.x).value;
  }

  // Center plates: Table 3 rows 3-4, Table 4 rows I.a-c.
  const auto& cp_front = col("centerplate_front_lb");
  const auto& cp_rear = col("centerplate_rear_lb");
  s["max_centerplate_front_lb"] = maxOf(refined("centerplate_front_lb").x);
  s["max_centerplate_rear_lb"] = maxOf(refined("centerplate_rear_lb").x);
  const json sep_front = timeOrNull(intervalsBelow(t, cp_front, 0.0));
  const json sep_rear = timeOrNull(intervalsBelow(t, cp_rear, 0.0));
  s["first_centerplate_front_separation_s"] = sep_front;
  s["first_centerplate_rear_separation_s"] = sep_rear;
  if (sep_front.is_null()) {
    s["first_centerplate_separation_s"] = sep_rear;
  } else if (sep_rear.is_null()) {
    s["first_centerplate_separation_s"] = sep_front;
  } else {
    s["first_centerplate_separation_s"] = std::min(sep_front.get<double>(), sep_rear.get<double>());
  }
  for (const auto& [key, name] : {std::pair<std::string, std::string>{"front", "centerplate_front_lb"},
                                  std::pair<std::string, std::string>{"rear", "centerplate_rear_lb"}}) {
    const UniformSignal f = filtered(name);
    // the static value is the record's first sample, not the filter's
    std::vector<double> fx = f.x;
    if (!fx.empty()) fx.front() = col(name).front();
    s["centerplate_" + key + "_response_cycles"] = responseCycles(f.t, fx, 0.1);
    s["centerplate_" + key + "_response_cycles_unfiltered"] = responseCycles(t, col(name), 0.1);
  }

  // Table 3 row 5.
  {
    const RefinedSignal b = refined("bolster_front_lateral_lb");
    s["max_bolster_front_lateral_lb"] = maxAbsOf(b.x);
  }

  // Table 3 rows 6-8: left front wheels (2-wheel total).
  const auto& wfl = col("wheels_front_left_lb");
  s["max_wheels_front_left_lb"] = maxOf(refined("wheels_front_left_lb").x);
  const std::vector<Interval> raw_lifts = intervalsBelow(t, wfl, 0.0);
  s["first_wheel_lift_s"] = timeOrNull(raw_lifts);
  {
    const UniformSignal f = filtered("wheels_front_left_lb");
    json durations = json::array(), intervals = json::array(), raw = json::array();
    for (const auto& iv : intervalsBelow(f.t, f.x, 0.0)) {
      durations.push_back(iv.duration_s());
      intervals.push_back(json::array({iv.start_s, iv.end_s}));
    }
    for (const auto& iv : raw_lifts) raw.push_back(json::array({iv.start_s, iv.end_s}));
    s["wheel_lift_durations_s"] = durations;
    s["wheel_lift_intervals_s"] = intervals;
    s["wheel_lift_intervals_unfiltered_s"] = raw;
  }

  // Abstract: maximum single-wheel load.
  double max_wheel = -std::numeric_limits<double>::infinity();
  for (const auto& w : wheelChannels()) max_wheel = std::max(max_wheel, maxOf(refined(w).x));
  s["max_wheel_load_lb"] = max_wheel;

  // Table 4 rows II.a-b: spring bottoming, on the low-passed switch (engaged where >= 0.5).
  json events = json::object(), between = json::object(), raw_events = json::object();
  for (const auto& g : springGroups()) {
    const std::string name = "spring_" + g + "_solid";
    const UniformSignal f = filtered(name);
    std::vector<double> released(f.x.size());
    for (std::size_t i = 0; i < f.x.size(); ++i) released[i] = 0.5 - f.x[i];   // <= 0: engaged
    const std::vector<Interval> solid = intervalsBelow(f.t, released, 0.0);
    json times = json::array(), lengths = json::array(), gaps = json::array();
    for (std::size_t k = 0; k < solid.size(); ++k) {
      times.push_back(solid[k].start_s);
      lengths.push_back(solid[k].duration_s());
      if (k > 0) gaps.push_back(solid[k].start_s - solid[k - 1].start_s);
    }
    events[g] = {{"count", static_cast<int>(solid.size())}, {"times_s", times}, {"durations_s", lengths}};
    between[g] = solid.size() >= 2 ? gaps : json(nullptr);
    raw_events[g] = {{"count", static_cast<int>(switchIntervals(t, col(name)).size())}};
  }
  s["spring_bottoming_events"] = events;
  s["spring_bottoming_events_unfiltered"] = raw_events;
  s["interval_between_bottomings_s"] = between;

  // Abstract and section 7.2: acceleration peak-to-peak values.
  for (const auto& [stem, channel] : accelerationChannels()) {
    const RefinedSignal a = refined(channel);
    const WindowedPeakToPeak pp = windowPP(a);
    s[stem + "_pp_g"] = pp.value;
    s["time_of_max_" + stem + "_pp_s"] = pp.value > 0.0 ? json(pp.time_s) : json(nullptr);
    s[stem + "_consecutive_pp_g"] = maxPeakToPeak(a.t, a.x).value;
  }

  requireFinite(s, "summary");

  json defs = json::object();
  for (const auto& [key, text] : definitionTable()) {
    const std::string placeholder = "<accel>";
    const auto at = key.find(placeholder);
    if (at == std::string::npos) {
      defs[key] = text;
      continue;
    }
    for (const auto& [stem, channel] : accelerationChannels()) {
      std::string k = key, d = text;
      k.replace(at, placeholder.size(), stem);
      const std::string generic = "the acceleration channel";
      const auto g = d.find(generic);
      if (g != std::string::npos) d.replace(g, generic.size(), channel);
      defs[k] = d;
    }
  }
  char window[160];
  std::snprintf(window, sizeof window, "%.6g s (%s)", opt.pp_window_s, opt.pp_window_source.c_str());
  defs["pp_window_s"] = window;
  char filter[200];
  std::snprintf(filter, sizeof filter,
                "zero-phase Butterworth (2-pole section forward and backward, SAE J211-1 App. C), "
                "-3 dB at %.6g Hz, on a linear resampling at %.6g Hz",
                opt.count_filter.cutoff_hz, opt.count_filter.sample_rate_hz);
  defs["count_filter"] = filter;
  char sampling[200];
  std::snprintf(sampling, sizeof sampling,
                "%zu samples from %.6g to %.6g s; %d local extrema refined between samples",
                t.size(), t.front(), t.back(), refined_count);
  defs["samples"] = sampling;
  s["definitions"] = defs;
  checkSummaryKeys(s);   // the writer's keys are the table's (output/SummaryKeys.h)
  return s;
}

// ---------------------------------------------------------------------------
// Terminal table

std::string formatSummaryTable(const nlohmann::json& summary) {
  struct Row {
    std::string quantity, value, unit;
  };
  std::vector<Row> rows;
  std::set<std::string> shown;

  auto add = [&](const std::string& key, const std::string& label, const std::string& unit) {
    if (!summary.contains(key)) return;
    shown.insert(key);
    rows.push_back({label, formatValue(summary.at(key)), unit});
  };

  add("max_roll_pp_deg", "Max. car body roll angle, peak to peak", "deg");
  add("time_of_max_roll_s", "  time of max. roll angle p-p", "s");
  add("max_centerplate_front_lb", "Max. front center plate load", "lb");
  add("max_centerplate_rear_lb", "Max. rear center plate load", "lb");
  add("first_centerplate_separation_s", "First center plate separation", "s");
  add("first_centerplate_front_separation_s", "  front", "s");
  add("first_centerplate_rear_separation_s", "  rear", "s");
  add("centerplate_front_response_cycles", "Center plate response cycles, front", "cycles");
  add("centerplate_rear_response_cycles", "Center plate response cycles, rear", "cycles");
  add("max_bolster_front_lateral_lb", "Max. front bolster lateral reaction", "lb");
  add("max_wheels_front_left_lb", "Max. wheel load, left front (2 wheels)", "lb");
  add("first_wheel_lift_s", "First wheel lift, left front", "s");
  add("wheel_lift_durations_s", "Wheel lift durations, left front", "s");
  add("wheel_lift_intervals_s", "Wheel lift intervals, left front", "s");
  add("max_wheel_load_lb", "Max. single wheel load", "lb");

  if (summary.contains("spring_bottoming_events") && summary.at("spring_bottoming_events").is_object()) {
    shown.insert("spring_bottoming_events");
    const json& ev = summary.at("spring_bottoming_events");
    std::vector<std::string> groups;
    for (const auto& g : springGroups()) {
      if (ev.contains(g)) groups.push_back(g);
    }
    for (auto it = ev.begin(); it != ev.end(); ++it) {
      if (std::find(groups.begin(), groups.end(), it.key()) == groups.end()) groups.push_back(it.key());
    }
    for (const auto& g : groups) {
      const json& e = ev.at(g);
      if (!e.is_object()) {
        rows.push_back({"Spring bottomings, " + groupLabel(g), formatValue(e), ""});
        continue;
      }
      rows.push_back({"Spring bottomings, " + groupLabel(g),
                      e.contains("count") ? formatValue(e.at("count")) : "?", "count"});
      if (e.contains("times_s") && !e.at("times_s").empty()) {
        rows.push_back({"  onset times", formatValue(e.at("times_s")), "s"});
      }
      if (e.contains("durations_s") && !e.at("durations_s").empty()) {
        rows.push_back({"  durations", formatValue(e.at("durations_s")), "s"});
      }
    }
  }
  if (summary.contains("interval_between_bottomings_s") &&
      summary.at("interval_between_bottomings_s").is_object()) {
    shown.insert("interval_between_bottomings_s");
    const json& ib = summary.at("interval_between_bottomings_s");
    std::vector<std::string> groups;
    for (const auto& g : springGroups()) {
      if (ib.contains(g)) groups.push_back(g);
    }
    for (auto it = ib.begin(); it != ib.end(); ++it) {
      if (std::find(groups.begin(), groups.end(), it.key()) == groups.end()) groups.push_back(it.key());
    }
    for (const auto& g : groups) {
      rows.push_back({"Interval between bottomings, " + groupLabel(g), formatValue(ib.at(g)), "s"});
    }
  }

  add("freight_lateral_pp_g", "Freight lateral acceleration, peak to peak", "g");
  add("time_of_max_freight_lateral_pp_s", "  time of max. p-p", "s");
  add("freight_vertical_pp_g", "Freight vertical acceleration, peak to peak", "g");
  add("time_of_max_freight_vertical_pp_s", "  time of max. p-p", "s");
  add("freight_longitudinal_pp_g", "Freight longitudinal acceleration, peak to peak", "g");
  add("time_of_max_freight_longitudinal_pp_s", "  time of max. p-p", "s");
  add("carbody_cg_lateral_pp_g", "Car body CG lateral acceleration, peak to peak", "g");
  add("time_of_max_carbody_cg_lateral_pp_s", "  time of max. p-p", "s");
  add("carbody_cg_vertical_pp_g", "Car body CG vertical acceleration, peak to peak", "g");
  add("time_of_max_carbody_cg_vertical_pp_s", "  time of max. p-p", "s");

  if (summary.is_object()) {
    for (auto it = summary.begin(); it != summary.end(); ++it) {
      if (shown.count(it.key()) || it.key() == "definitions") continue;
      rows.push_back({it.key(), formatValue(it.value()), unitFromKey(it.key())});
    }
  }

  // Scalars are right-aligned in the value column; lists start at the column
  // and may run past it (the unit then follows the list).
  auto isScalar = [](const Row& r) { return r.value.find(", ") == std::string::npos; };
  Row header{"Quantity", "Value", "Unit"};
  std::size_t wq = header.quantity.size(), wv = header.value.size();
  for (const auto& r : rows) {
    wq = std::max(wq, r.quantity.size());
    if (isScalar(r)) wv = std::max(wv, r.value.size());
  }
  std::ostringstream os;
  auto line = [&](const Row& r) {
    std::string q = r.quantity, v = r.value;
    q.resize(wq, ' ');
    if (v.size() < wv) {
      if (isScalar(r)) {
        v.insert(0, wv - v.size(), ' ');
      } else {
        v.resize(wv, ' ');
      }
    }
    std::string text = q + "  " + v + "  " + r.unit;
    while (!text.empty() && text.back() == ' ') text.pop_back();
    os << text << '\n';
  };
  line(header);
  os << std::string(wq, '-') << "  " << std::string(wv, '-') << "  " << std::string(6, '-') << '\n';
  for (const auto& r : rows) line(r);
  return os.str();
}

}  // namespace railcar
