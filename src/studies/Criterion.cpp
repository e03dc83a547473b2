#include "studies/Criterion.h"

#include <algorithm>
#include <cmath>

#include "analysis/SustainedLevel.h"
#include "core/Error.h"
#include "output/ExtremumRefinement.h"
#include "output/Summary.h"
#include "output/WindowPeakToPeak.h"

namespace railcar::studies {

namespace {

struct Value {
  double value = 0.0;
  double time_s = 0.0;
};

Value evaluateSignal(Evaluation e, const std::vector<double>& t, const std::vector<double>& x, double window_s) {
  Value v;
  switch (e) {
    case Evaluation::Peak:
    case Evaluation::Maximum:
    case Evaluation::Minimum: {
      const RefinedSignal r = refineExtrema(t, x);
      std::size_t best = 0;
      auto score = [&](std::size_t i) {
        return e == Evaluation::Peak ? std::fabs(r.x[i]) : e == Evaluation::Maximum ? r.x[i] : -r.x[i];
      };
      for (std::size_t i = 1; i < r.x.size(); ++i)
        if (score(i) > score(best)) best = i;
      v.value = e == Evaluation::Peak ? std::fabs(r.x[best]) : r.x[best];
      v.time_s = r.t[best];
      break;
    }
    case Evaluation::PeakToPeak: {
      const RefinedSignal r = refineExtrema(t, x);
      const WindowedPeakToPeak pp = windowedPeakToPeak(r.t, r.x, window_s);
      v.value = pp.value;
      v.time_s = pp.time_s;
      break;
    }
    case Evaluation::WindowMinimum:
    case Evaluation::WindowMaximum: {
      const analysis::SustainedLevel s = e == Evaluation::WindowMinimum ? analysis::sustainedMinimum(t, x, window_s)
                                                                        : analysis::sustainedMaximum(t, x, window_s);
      v.value = s.value;
      v.time_s = s.start_s;
      break;
    }
    case Evaluation::LongestInterval: {
      for (const Interval& i : intervalsBelow(t, x, 0.0))
        if (i.duration_s() > v.value) {
          v.value = i.duration_s();
          v.time_s = i.start_s;
        }
      break;
    }
  }
  if (v.value == 0.0) v.value = 0.0;   // no -0 in the results (e.g. an open side bearing's -0 lb)
  return v;
}

}  // namespace

CriterionResult evaluateCriterion(const Criterion& c, const TimeSeries& dense, const StaticReference& reference,
                                  double pp_window_s) {
  const QuantityDefinition* q = findQuantity(c.quantity);
  if (!q) throw Error("criterion " + c.id + ": unknown quantity '" + c.quantity + "'");
  CriterionResult r;
  r.id = c.id;
  r.unit = c.evaluation == Evaluation::LongestInterval ? "s" : q->unit;
  r.limit = c.limit;
  r.lower_limit = isLowerLimit(c.evaluation);
  const double window = c.evaluation == Evaluation::PeakToPeak && c.window_s <= 0.0 ? pp_window_s : c.window_s;
  try {
    bool first = true;
    for (const ComponentSignal& s : quantitySignals(c.quantity, dense, reference, c.v_floor_fraction)) {
      const Value v = evaluateSignal(c.evaluation, dense.time(), s.x, window);
      const bool worse = r.lower_limit ? v.value < r.value : v.value > r.value;
      if (first || worse) {
        r.value = v.value;
        r.time_s = v.time_s;
        r.component = s.component;
        first = false;
      }
    }
  } catch (const Error& e) {
    throw Error("criterion " + c.id + " (" + c.quantity + "): " + e.what());
  }
  if (c.limit) {
    r.judged = true;
    r.margin = r.lower_limit ? r.value - *c.limit : *c.limit - r.value;
    r.normalized_margin = *c.limit != 0.0 ? r.margin / std::fabs(*c.limit) : r.margin;
    r.pass = r.margin >= 0.0;
  }
  return r;
}

nlohmann::json criterionResultJson(const CriterionResult& r, const Criterion& c) {
  nlohmann::json j;
  j["id"] = r.id;
  j["quantity"] = c.quantity;
  j["evaluation"] = evaluationName(c.evaluation);
  j["value"] = r.value;
  j["unit"] = r.unit;
  j["component"] = r.component;
  j["time_s"] = r.time_s;
  j["limit"] = r.limit ? nlohmann::json(*r.limit) : nlohmann::json(nullptr);
  j["limit_type"] = r.lower_limit ? "lower" : "upper";
  j["margin"] = r.margin;
  j["pass"] = r.judged ? nlohmann::json(r.pass) : nlohmann::json(nullptr);
  return j;
}

}  // namespace railcar::studies
