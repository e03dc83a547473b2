#include "track/TrackCheck.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>

#include "core/Error.h"
#include "core/YamlReader.h"

namespace railcar {

namespace {
constexpr double kInPerFt = 12.0;
constexpr const char* kSchema = "railcar-track-limits-1";
}  // namespace

const std::vector<std::string>& trackCheckNames() {
  static const std::vector<std::string> names = {"crosslevel_deviation", "warp_62ft",         "profile_mco_62ft",
                                                 "alignment_mco_62ft",   "runoff_31ft",       "harmonic_crosslevel"};
  return names;
}

TrackLimits loadTrackLimits(const std::string& path) {
  using yaml::YamlMap;
  YamlMap root = YamlMap::document(yaml::loadYamlFile(path), path);
  root.requireSchema(kSchema);
  TrackLimits out;
  out.file = path;
  out.name = root.string("name");
  for (auto& [name, m] : root.entries("checks")) {
    if (std::find(trackCheckNames().begin(), trackCheckNames().end(), name) == trackCheckNames().end())
      throw InputError(path, "checks." + name, "unknown check (expected one of: " + yaml::joinNames(trackCheckNames()) + ")");
    TrackLimit l;
    l.name = name;
    l.section = m.string("section");
    if (name != "harmonic_crosslevel" && name != "crosslevel_deviation")
      l.base_length_in = m.positive("base_length_ft", "ft") * kInPerFt;
    const std::optional<YAML::Node> list = m.value("limit_in");
    if (list && (!list->IsSequence() || list->size() != 5))
      m.reportError("limit_in", "expected a list of 5 limits (in; classes 1..5; n/a where the section has none), got " +
                                    yaml::describe(*list));
    else if (list)
      for (const YAML::Node& v : *list) {
        if (v.IsScalar() && v.Scalar() == "n/a") {
          l.limit_in.push_back(std::numeric_limits<double>::quiet_NaN());
          continue;
        }
        const std::optional<double> x = yaml::parseNumber(v);
        if (!x || !yaml::satisfies(*x, yaml::Bound::Positive)) {
          m.reportError("limit_in", "expected positive numbers (in) or n/a, got " + yaml::describe(v));
          break;
        }
        l.limit_in.push_back(*x);
      }
    m.finish();
    out.checks.push_back(l);
  }
  root.finish();
  for (const std::string& n : trackCheckNames())
    if (std::none_of(out.checks.begin(), out.checks.end(), [&](const TrackLimit& l) { return l.name == n; }))
      throw InputError(path, "checks." + n, "missing required key");
  return out;
}

namespace {

/// Runs of |x_k| > limit as exceedances (worst sample of each run).
void collect(const std::vector<double>& x, double s0, double h, double limit, const std::string& where,
             std::size_t first, std::size_t last, CheckResult& r) {
  std::size_t k = first;
  while (k < last) {
    if (!(std::fabs(x[k]) > limit)) {
      ++k;
      continue;
    }
    Exceedance e;
    e.where = where;
    e.from_in = s0 + h * double(k);
    std::size_t worst = k;
    while (k < last && std::fabs(x[k]) > limit) {
      if (std::fabs(x[k]) > std::fabs(x[worst])) worst = k;
      ++k;
    }
    e.to_in = s0 + h * double(k - 1);
    e.at_in = s0 + h * double(worst);
    e.value_in = x[worst];
    r.exceedances.push_back(e);
  }
  for (std::size_t j = first; j < last; ++j)
    if (std::fabs(x[j]) > std::fabs(r.max_in)) {
      r.max_in = x[j];
      r.max_at_in = s0 + h * double(j);
    }
}

/// max - min of x over the centered window of +-half samples (monotone deques, O(n)).
std::vector<double> windowRange(const std::vector<double>& x, std::size_t half) {
  const std::size_t n = x.size();
  std::vector<double> out(n, 0.0);
  std::deque<std::size_t> mx, mn;
  std::size_t hi = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t want = std::min(n - 1, k + half);
    while (hi <= want) {
      while (!mx.empty() && x[mx.back()] <= x[hi]) mx.pop_back();
      mx.push_back(hi);
      while (!mn.empty() && x[mn.back()] >= x[hi]) mn.pop_back();
      mn.push_back(hi);
      ++hi;
    }
    const std::size_t lo = k >= half ? k - half : 0;
    while (mx.front() < lo) mx.pop_front();
    while (mn.front() < lo) mn.pop_front();
    out[k] = x[mx.front()] - x[mn.front()];
  }
  return out;
}

}  // namespace

TrackCheckReport checkTrack(const SampledTrack& t, const TrackLimits& limits, int cls, double rail_length_in,
                            bool runoff_everywhere) {
  if (cls >= 6)
    throw ArgumentError("class",
                        "classes 6 and higher are 49 CFR 213 Subpart G (213.327, 213.331), not in this checker; "
                        "expected 1, 2, 3, 4 or 5",
                        std::to_string(cls));
  if (cls < 1) throw ArgumentError("class", "expected 1, 2, 3, 4 or 5", std::to_string(cls));
  TrackCheckReport rep;
  rep.fra_class = cls;
  rep.spacing_in = t.spacing_in();
  rep.start_in = t.start_in();
  rep.end_in = t.end_in();
  const std::size_t n = t.size();
  const double h = t.spacing_in(), s0 = t.start_in();
  const std::vector<double>& zl = t.channel(SampledTrack::LeftVertical);
  const std::vector<double>& zr = t.channel(SampledTrack::RightVertical);
  const std::vector<double>& yl = t.channel(SampledTrack::LeftLateral);
  const std::vector<double>& yr = t.channel(SampledTrack::RightLateral);
  std::vector<double> c(n);
  for (std::size_t k = 0; k < n; ++k) c[k] = zl[k] - zr[k];
  auto samples = [&](double length_in) { return static_cast<std::size_t>(std::lround(length_in / h)); };

  for (const std::string& name : trackCheckNames()) {
    const TrackLimit& L = *std::find_if(limits.checks.begin(), limits.checks.end(),
                                        [&](const TrackLimit& l) { return l.name == name; });
    CheckResult r;
    r.name = name;
    r.section = L.section;
    r.limit_in = L.limit_in[cls - 1];
    r.applicable = !std::isnan(r.limit_in) && (name != "runoff_31ft" || runoff_everywhere);
    if (!r.applicable) {
      rep.checks.push_back(r);
      continue;
    }
    if (name == "crosslevel_deviation") {
      collect(c, s0, h, r.limit_in, "track", 0, n, r);
    } else if (name == "warp_62ft") {
      // "any two points less than 62 feet apart": window of +-(B/2 - h/2), strictly shorter than B
      const std::size_t half = std::max<std::size_t>(1, samples(0.5 * L.base_length_in - 0.5 * h));
      collect(windowRange(c, half), s0, h, r.limit_in, "track", 0, n, r);
    } else if (name == "profile_mco_62ft" || name == "alignment_mco_62ft") {
      const std::size_t half = samples(0.5 * L.base_length_in);
      const bool profile = name == "profile_mco_62ft";
      if (n > 2 * half && half > 0)
        for (int rail = 0; rail < 2; ++rail) {
          const std::vector<double>& x = profile ? (rail == 0 ? zl : zr) : (rail == 0 ? yl : yr);
          std::vector<double> m(n, 0.0);
          for (std::size_t k = half; k + half < n; ++k) m[k] = x[k] - 0.5 * (x[k - half] + x[k + half]);
          collect(m, s0, h, r.limit_in, rail == 0 ? "left rail" : "right rail", half, n - half, r);
        }
    } else if (name == "runoff_31ft") {
      const std::size_t b = samples(L.base_length_in);
      if (n > b && b > 0)
        for (int rail = 0; rail < 2; ++rail) {
          const std::vector<double>& x = rail == 0 ? zl : zr;
          std::vector<double> d(n, 0.0);
          for (std::size_t k = 0; k + b < n; ++k) d[k] = x[k + b] - x[k];
          collect(d, s0, h, r.limit_in, rail == 0 ? "left rail" : "right rail", 0, n - b, r);
        }
    } else if (name == "harmonic_crosslevel") {
      const std::size_t step = samples(0.5 * rail_length_in);
      if (step > 0 && n > 6 * step) {
        std::vector<double> v(n, 0.0);
        for (std::size_t k = 0; k + 6 * step < n; ++k) {
          double smallest = std::numeric_limits<double>::infinity();
          for (int j = 0; j < 6; ++j)
            smallest = std::min(smallest, std::fabs(c[k + (j + 1) * step] - c[k + j * step]));
          v[k] = smallest;
        }
        collect(v, s0, h, r.limit_in, "track", 0, n - 6 * step, r);
      }
    }
    rep.checks.push_back(r);
  }
  return rep;
}

}  // namespace railcar
