#include "engines/EngineRegistry.h"
#include "validation/Validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <regex>
#include <sstream>

#include "analysis/Spectrum.h"
#include "analysis/Sweep.h"
#include "core/Error.h"
#include "core/YamlReader.h"
#include "output/CsvWriter.h"
#include "output/Summary.h"
#include "scenario/ScenarioLoader.h"
#include "validation/Parallel.h"

namespace railcar::validation {

namespace {

using yaml::Bound;
using yaml::YamlMap;

bool validMetric(const std::string& m) {
  return m.rfind("summary:/", 0) == 0 || m.rfind("summary_max:/", 0) == 0 || m == "sweep:critical_speed_mph" ||
         (m.rfind("spectrum:", 0) == 0 &&
          (m.size() > 22 && (m.substr(m.size() - 22) == ":dominant_frequency_hz" ||
                             m.substr(m.size() - 19) == ":dominant_amplitude")));
}

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

nlohmann::json numberOrNull(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

double populationStd(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - mean) * (v - mean);
  return std::sqrt(s / static_cast<double>(x.size()));
}

double sampleStd(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double n = static_cast<double>(x.size());
  return populationStd(x) * std::sqrt(n / (n - 1.0));
}

}  // namespace

bool Case::needsSweep() const {
  return !speed_mph || std::any_of(quantities.begin(), quantities.end(),
                                   [](const Quantity& q) { return q.metric == "sweep:critical_speed_mph"; });
}

Case loadCase(const std::string& path) {
  YamlMap doc = YamlMap::document(yaml::loadYamlFile(path), path);
  doc.requireSchema("railcar-validation-2");
  Case c;
  c.source_file = path;
  c.name = doc.string("name");
  c.title = doc.string("title");
  c.scenario = doc.string("scenario");
  if (auto node = doc.value("speed_mph")) {
    if (node->IsScalar() && node->Scalar() == "critical") {
      c.speed_mph = std::nullopt;
    } else if (auto v = yaml::parseNumber(*node); v && yaml::satisfies(*v, Bound::Positive)) {
      c.speed_mph = *v;
    } else {
      doc.reportError("speed_mph", "expected a positive number (mph) or critical, got " + yaml::describe(*node));
    }
  }
  c.critical_speed_search_mph = doc.string("critical_speed_search_mph");
  c.duration_s = doc.positive("duration_s", "s");
  c.freight_location = doc.string("freight_location");
  c.spectrum_start_s = doc.nonNegative("spectrum_start_s", "s");
  c.report_figures = doc.choice<bool>("report_figures", {{"true", true}, {"false", false}});
  for (auto& [name, q] : doc.entries("quantities")) {
    Quantity x;
    x.name = name;
    x.metric = q.string("metric");
    if (!x.metric.empty() && !validMetric(x.metric))
      q.reportError("metric", "expected summary:/POINTER, summary_max:/POINTER, sweep:critical_speed_mph or "
                              "spectrum:CHANNEL:dominant_frequency_hz|dominant_amplitude, got \"" + x.metric + "\"");
    x.paper = q.number("paper", Bound::Finite, "");
    x.paper_source = q.string("paper_source");
    x.data_uncertainty = q.positive("data_uncertainty", "standard uncertainty in the quantity's units");
    x.data_uncertainty_reason = q.string("data_uncertainty_reason");
    if (auto node = q.value("recorded")) {
      if (!node->IsMap()) {
        q.reportError("recorded", "expected a mapping {ENGINE: consistent|inconsistent}, got " + yaml::describe(*node));
      } else {
        for (const auto& kv : *node) {
          const std::string v = kv.second.IsScalar() ? kv.second.Scalar() : "";
          if (v != "consistent" && v != "inconsistent")
            q.reportError("recorded", "expected consistent or inconsistent for " + kv.first.as<std::string>() +
                                          ", got " + yaml::describe(kv.second));
          else
            x.recorded[kv.first.as<std::string>()] = v == "consistent";
        }
      }
    }
    q.finish();
    c.quantities.push_back(x);
  }
  doc.finish();
  if (c.quantities.empty()) throw InputError(path, "quantities", "expected at least one quantity, got none");
  if (c.needsSweep() && c.critical_speed_search_mph == "none")
    throw InputError(path, "critical_speed_search_mph",
                     "expected LO:HI:STEP (the case needs the critical speed), got \"none\"");
  if (c.needsSweep()) {
    try {
      analysis::parseSpeeds(c.critical_speed_search_mph, "critical_speed_search_mph");
    } catch (const Error& e) {
      throw InputError(path, "critical_speed_search_mph", e.what());
    }
  }
  return c;
}

std::vector<Case> loadCases(const std::string& directory) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  if (ec) throw Error("validation cases: cannot read directory '" + directory + "': " + ec.message());
  if (files.empty()) throw Error("validation cases: no *.yaml files in '" + directory + "'");
  std::sort(files.begin(), files.end());
  std::vector<Case> cases;
  for (const auto& f : files) cases.push_back(loadCase(f));
  return cases;
}

CaseRun evaluateCase(const Case& c, const ParameterSpace& space, const EvaluationSettings& s) {
  const VehicleParameters vehicle = space.vehicle(s.overrides);
  Scenario scenario = space.scenario(resolveScenarioPath(c.scenario), vehicle, s.overrides);
  if (s.track) scenario.track = *s.track;
  applyScenarioOverrides(scenario, std::nullopt, c.duration_s, c.freight_location, vehicle);
  scenario.output_interval_s *= s.output_interval_scale;
  CaseRun out;
  std::optional<double> critical;
  if (c.needsSweep()) {
    const auto speeds = analysis::parseSpeeds(c.critical_speed_search_mph, "critical_speed_search_mph");
    out.sweep_step_mph = speeds.size() > 1 ? speeds[1] - speeds[0] : 0.0;
    if (s.speed_mph) {
      critical = s.speed_mph;
    } else {
      analysis::SweepOptions so;
      so.engine = s.engine;
      so.engine_settings = s.engine_settings;
      so.integrator = s.integrator;
      so.jobs = s.jobs;
      const analysis::SweepResult sweep = analysis::runSweep(vehicle, scenario, speeds, so);
      critical = sweep.critical_speed_mph;
      if (!s.artifacts.empty()) {
        std::filesystem::create_directories(s.artifacts);
        writeTextFileAtomically(s.artifacts + "/sweep.json", analysis::sweepJson(sweep).dump(2) + "\n");
      }
    }
  }
  out.speed_mph = c.speed_mph ? *c.speed_mph : *critical;
  applyScenarioOverrides(scenario, out.speed_mph, std::nullopt, "", vehicle);
  auto e = makeEngine(s.engine, vehicle, scenario, s.engine_settings);
  const RunResult r = simulate(*e, scenario, s.integrator, {}, runControlFor(scenario, vehicle));
  const nlohmann::json summary = summarizeRun(r);
  if (!s.artifacts.empty()) {
    std::filesystem::create_directories(s.artifacts);
    nlohmann::json doc = summary;
    doc["run"] = {{"engine", e->name()}, {"scenario", scenario.name}, {"speed_mph", out.speed_mph},
                  {"duration_s", scenario.duration_s}, {"freight_location", scenario.freight.name}};
    writeTimeSeriesCsv(r.series, s.artifacts + "/timeseries.csv");
    writeTextFileAtomically(s.artifacts + "/summary.json", doc.dump(2) + "\n");
  }
  for (const Quantity& q : c.quantities) {
    std::optional<double> value;
    const std::string& m = q.metric;
    if (m == "sweep:critical_speed_mph") {
      value = critical;
    } else if (m.rfind("summary:", 0) == 0 || m.rfind("summary_max:", 0) == 0) {
      const bool max = m.rfind("summary_max:", 0) == 0;
      const nlohmann::json::json_pointer ptr(m.substr(max ? 12 : 8));
      if (!summary.contains(ptr)) {
        // an element of a list that this run did not produce (e.g. fewer bottomings) has no value;
        // a key that summary.json never has is an error of the case file
        auto parent = ptr.parent_pointer();
        while (!parent.empty() && !summary.contains(parent)) parent = parent.parent_pointer();
        if (!parent.empty()) {
          out.values.push_back(std::nullopt);
          continue;
        }
        throw Error(c.source_file + ": quantities." + q.name + ".metric: summary.json has no " + ptr.to_string());
      }
      const auto& v = summary.at(ptr);
      if (max && v.is_array() && !v.empty()) {
        double best = v[0].get<double>();
        for (const auto& x : v) best = std::max(best, x.get<double>());
        value = best;
      } else if (!max && v.is_number()) {
        value = v.get<double>();
      }
    } else {   // spectrum:CHANNEL:what
      const auto first = m.find(':'), last = m.rfind(':');
      const std::string channel = m.substr(first + 1, last - first - 1), what = m.substr(last + 1);
      const auto& t = r.series.time();
      const auto& x = r.series.column(channel);
      std::vector<double> window;
      for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= c.spectrum_start_s) window.push_back(x[i]);
      const auto comp = analysis::dominantComponent(window, 1.0 / scenario.output_interval_s);
      value = what == "dominant_frequency_hz" ? comp.frequency_hz : comp.amplitude;
    }
    if (value && !std::isfinite(*value)) value.reset();
    out.values.push_back(value);
  }
  return out;
}

InputSet loadInputSet(const std::string& path) {
  YamlMap doc = YamlMap::document(yaml::loadYamlFile(path), path);
  doc.requireSchema("railcar-lost-parameters-1");
  InputSet s;
  s.source_file = path;
  const double n = doc.number("latin_hypercube_samples", Bound::NonNegative, "samples");
  const double seed = doc.number("seed", Bound::NonNegative, "");
  for (auto& [key, p] : doc.entries("parameters")) {
    InputParameter x;
    x.key = key;
    auto node = p.value("levels");
    if (node && node->IsSequence()) {
      x.discrete = true;
      for (const auto& l : *node) x.levels.push_back(l.Scalar());
      if (x.levels.size() < 2) p.reportError("levels", "expected at least two keyword values");
    } else if (node && node->IsMap() && (*node)["low"] && (*node)["high"]) {
      const auto lo = yaml::parseNumber((*node)["low"]), hi = yaml::parseNumber((*node)["high"]);
      if (!lo || !hi || !(*lo < *hi))
        p.reportError("levels", "expected {low: NUMBER, high: NUMBER} with low < high");
      else
        x.low = *lo, x.high = *hi;
    } else if (node) {
      p.reportError("levels", "expected a list of keywords or {low: NUMBER, high: NUMBER}, got " + yaml::describe(*node));
    }
    x.reason = p.string("reason");
    p.finish();
    s.parameters.push_back(x);
  }
  doc.finish();
  if (n != std::floor(n) || n > 1000)
    throw InputError(path, "latin_hypercube_samples", "expected a whole number 0..1000, got " + fmt(n));
  s.lhs_samples = static_cast<int>(n);
  s.seed = static_cast<unsigned>(seed);
  return s;
}

InputUncertainty combineInputUncertainty(const InputSet& inputs, const std::vector<std::string>& nominal_texts,
                                         std::optional<double> nominal, const std::vector<Sensitivity>& oat,
                                         const std::vector<std::optional<double>>& hypercube) {
  InputUncertainty u;
  u.one_at_a_time = oat;
  double sum = 0.0;
  for (std::size_t p = 0; p < inputs.parameters.size(); ++p) {
    const InputParameter& par = inputs.parameters[p];
    std::vector<double> values;   // the quantity at the nominal and at each value tried
    if (nominal) values.push_back(*nominal);
    for (const auto& s : oat)
      if (s.key == par.key && s.result) values.push_back(*s.result);
    if (values.size() < 2) continue;
    double ui;
    if (par.discrete) {
      // each level equally likely: the population std over the levels (the nominal is one of them)
      std::vector<double> levels;
      if (nominal) levels.push_back(*nominal);
      for (const auto& s : oat)
        if (s.key == par.key && s.result && s.value != nominal_texts[p]) levels.push_back(*s.result);
      ui = populationStd(levels);
    } else {
      // uniform on [low, high]: a linear response has std = spread / sqrt(12)
      const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
      ui = (*hi - *lo) / std::sqrt(12.0);
    }
    sum += ui * ui;
  }
  u.u_one_at_a_time = std::sqrt(sum);
  std::vector<double> h;
  for (const auto& v : hypercube)
    if (v) h.push_back(*v);
  u.hypercube_valid = static_cast<int>(h.size());
  u.u_hypercube = sampleStd(h);
  u.u_input = std::max(u.u_one_at_a_time, u.u_hypercube);
  return u;
}

std::vector<std::vector<InputUncertainty>> propagateInputs(const std::vector<Case>& cases, const ParameterSpace& space,
                                                           const InputSet& inputs, const EvaluationSettings& settings,
                                                           int jobs, const Progress& progress) {
  // the evaluations: per case, the nominal, the one-at-a-time points and the hypercube samples
  struct Point {
    std::size_t case_index;
    Overrides overrides;
    int oat = -1;           // index into the case's one-at-a-time list, or -1
    int sample = -1;        // hypercube sample, or -1
    std::string key, value; // one-at-a-time
  };
  std::vector<Point> points;
  std::vector<std::vector<std::string>> nominal_texts(cases.size());
  std::vector<int> oat_count(cases.size(), 0);
  // the hypercube: per parameter a random permutation of the strata, one uniform draw in each
  std::mt19937 rng(inputs.seed);
  const int n = inputs.lhs_samples;
  std::vector<std::vector<std::string>> lhs(inputs.parameters.size(), std::vector<std::string>(n));
  for (std::size_t p = 0; p < inputs.parameters.size(); ++p) {
    std::vector<int> strata(n);
    for (int i = 0; i < n; ++i) strata[i] = i;
    std::shuffle(strata.begin(), strata.end(), rng);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const InputParameter& par = inputs.parameters[p];
    for (int i = 0; i < n; ++i) {
      const double x = (strata[i] + u01(rng)) / n;
      if (par.discrete) {
        const auto k = std::min<std::size_t>(par.levels.size() - 1, static_cast<std::size_t>(x * par.levels.size()));
        lhs[p][i] = par.levels[k];
      } else {
        lhs[p][i] = scalarText(par.low + x * (par.high - par.low));
      }
    }
  }
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const std::string scen = resolveScenarioPath(cases[ci].scenario);
    for (const auto& par : inputs.parameters) {
      auto it = settings.overrides.find(par.key);
      nominal_texts[ci].push_back(it != settings.overrides.end() ? it->second : space.text(par.key, scen));
    }
    points.push_back({ci, settings.overrides, -1, -1, "", ""});
    for (std::size_t p = 0; p < inputs.parameters.size(); ++p) {
      const InputParameter& par = inputs.parameters[p];
      std::vector<std::string> tries = par.levels;
      if (!par.discrete) tries = {scalarText(par.low), scalarText(par.high)};
      for (const auto& v : tries) {
        const bool same = par.discrete ? v == nominal_texts[ci][p]
                                       : std::fabs(std::stod(v) - std::stod(nominal_texts[ci][p])) <=
                                             1e-12 * std::max(1.0, std::fabs(std::stod(v)));
        if (same) continue;
        Overrides o = settings.overrides;
        o[par.key] = v;
        points.push_back({ci, o, oat_count[ci]++, -1, par.key, v});
      }
    }
    for (int i = 0; i < n; ++i) {
      Overrides o = settings.overrides;
      for (std::size_t p = 0; p < inputs.parameters.size(); ++p) o[inputs.parameters[p].key] = lhs[p][i];
      points.push_back({ci, o, -1, i, "", ""});
    }
  }
  std::vector<CaseRun> runs(points.size());
  std::mutex m;
  std::size_t done = 0;
  parallelFor(points.size(), jobs, [&](std::size_t i) {
    EvaluationSettings s = settings;
    s.overrides = points[i].overrides;
    s.jobs = 1;
    s.artifacts.clear();
    runs[i] = evaluateCase(cases[points[i].case_index], space, s);
    std::lock_guard<std::mutex> lock(m);
    ++done;
    if (progress && (done % 10 == 0 || done == points.size()))
      progress("input uncertainty: " + std::to_string(done) + " of " + std::to_string(points.size()) + " runs");
  });
  std::vector<std::vector<InputUncertainty>> out(cases.size());
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    for (std::size_t qi = 0; qi < cases[ci].quantities.size(); ++qi) {
      std::optional<double> nominal;
      std::vector<Sensitivity> oat;
      std::vector<std::optional<double>> hyper;
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (points[i].case_index != ci) continue;
        const auto& v = runs[i].values[qi];
        if (points[i].oat >= 0) oat.push_back({points[i].key, points[i].value, v});
        else if (points[i].sample >= 0) hyper.push_back(v);
        else nominal = v;
      }
      out[ci].push_back(combineInputUncertainty(inputs, nominal_texts[ci], nominal, oat, hyper));
    }
  }
  return out;
}

double validationUncertainty(double u_input, double u_num, double u_data) {
  return kCoverageFactor * std::sqrt(u_input * u_input + u_num * u_num + u_data * u_data);
}

int Report::consistentCount() const {
  return static_cast<int>(std::count_if(results.begin(), results.end(), [](const auto& r) { return r.consistent; }));
}

int Report::regressions() const {
  return static_cast<int>(std::count_if(results.begin(), results.end(), [](const auto& r) { return r.regression; }));
}

Report run(const std::vector<Case>& cases, const ParameterSpace& space, const EvaluationSettings& settings,
           const std::vector<std::vector<InputUncertainty>>& input, const Progress& progress) {
  Report report;
  for (const auto& [k, v] : settings.overrides) report.reading += (report.reading.empty() ? "" : ",") + k + "=" + v;
  {
    const VehicleParameters vehicle = space.vehicle(settings.overrides);
    report.engine = cases.empty() ? settings.engine
                                  : makeEngine(settings.engine, vehicle,
                                               loadScenario(resolveScenarioPath(cases.front().scenario), vehicle),
                                               settings.engine_settings)->name();
  }
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const Case& c = cases[ci];
    if (progress) progress(c.name + (c.needsSweep() ? ": sweep " + c.critical_speed_search_mph + " mph and run" : ": run"));
    EvaluationSettings s = settings;
    if (!settings.artifacts.empty()) s.artifacts = settings.artifacts + "/" + c.name + "-" + report.engine;
    const CaseRun nominal = evaluateCase(c, space, s);
    // numerical uncertainty at the case's speed: a tighter tolerance and a finer output grid
    EvaluationSettings tight = settings, fine = settings;
    tight.artifacts.clear();
    fine.artifacts.clear();
    tight.speed_mph = fine.speed_mph = nominal.speed_mph;
    tight.integrator.relative_tolerance /= 10.0;
    tight.integrator.absolute_tolerance /= 10.0;
    tight.integrator.rk4_step_s /= 10.0;
    fine.output_interval_scale = 0.5;
    CaseRun rt, rf;
    parallelFor(2, settings.jobs, [&](std::size_t i) { (i == 0 ? rt : rf) = evaluateCase(c, space, i == 0 ? tight : fine); });
    for (std::size_t qi = 0; qi < c.quantities.size(); ++qi) {
      QuantityResult res;
      res.case_name = c.name;
      res.quantity = c.quantities[qi];
      res.speed_mph = nominal.speed_mph;
      res.value = nominal.values[qi];
      if (!input.empty()) res.input = input[ci][qi];
      double un2 = 0.0;
      if (res.quantity.metric == "sweep:critical_speed_mph") {
        un2 = nominal.sweep_step_mph * nominal.sweep_step_mph / 12.0;   // the search grid, uniform
      } else if (res.value) {
        for (const auto* other : {&rt, &rf})
          if (other->values[qi]) un2 += std::pow(*other->values[qi] - *res.value, 2);
      }
      res.u_num = std::sqrt(un2);
      res.u_val = validationUncertainty(res.input.u_input, res.u_num, res.quantity.data_uncertainty);
      res.consistent = res.value && std::fabs(*res.value - res.quantity.paper) <= res.u_val;
      if (settings.overrides.empty()) {
        auto it = res.quantity.recorded.find(report.engine);
        res.regression = it != res.quantity.recorded.end() && it->second && !res.consistent;
      }
      report.results.push_back(res);
    }
  }
  return report;
}

nlohmann::json verdictJson(const Report& report) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : report.results)
    rows.push_back({{"case", r.case_name},
                    {"name", r.quantity.name},
                    {"paper", r.quantity.paper},
                    {"railcar", numberOrNull(r.value)},
                    {"E", numberOrNull(r.E())},
                    {"u_val", r.u_val},
                    {"consistent", r.consistent}});
  return {{"quantities", rows}, {"consistent_count", report.consistentCount()},
          {"total", static_cast<int>(report.results.size())}};
}

nlohmann::json reportJson(const Report& report) {
  nlohmann::json doc = verdictJson(report);
  for (std::size_t i = 0; i < report.results.size(); ++i) {
    const auto& r = report.results[i];
    auto& row = doc["quantities"][i];
    row["metric"] = r.quantity.metric;
    row["speed_mph"] = r.speed_mph;
    row["u_input"] = r.input.u_input;
    row["u_input_one_at_a_time"] = r.input.u_one_at_a_time;
    row["u_input_hypercube"] = r.input.u_hypercube;
    row["hypercube_samples_with_value"] = r.input.hypercube_valid;
    row["u_num"] = r.u_num;
    row["u_data"] = r.quantity.data_uncertainty;
    row["coverage_factor"] = kCoverageFactor;
    row["regression"] = r.regression;
    nlohmann::json sens = nlohmann::json::array();
    for (const auto& s : r.input.one_at_a_time)
      sens.push_back({{"key", s.key}, {"value", s.value}, {"railcar", numberOrNull(s.result)}});
    row["one_at_a_time"] = sens;
  }
  doc["engine"] = report.engine;
  doc["reading"] = report.reading;
  doc["regressions"] = report.regressions();
  return doc;
}

std::string formatReportTable(const Report& report) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "%-22s %-32s %10s %10s %10s %9s %9s %9s %9s  %s\n", "case", "quantity", "paper",
                "railcar", "E", "u_input", "u_num", "u_D", "u_val", "verdict");
  out << "validation on engine " << report.engine << (report.reading.empty() ? "" : " with " + report.reading)
      << " (u_val = " << fmt(kCoverageFactor) << " sqrt(u_input^2 + u_num^2 + u_D^2))\n"
      << line;
  for (const auto& r : report.results) {
    std::snprintf(line, sizeof line, "%-22s %-32s %10s %10s %10s %9s %9s %9s %9s  %s%s\n", r.case_name.c_str(),
                  r.quantity.name.c_str(), fmt(r.quantity.paper).c_str(), r.value ? fmt(*r.value).c_str() : "none",
                  r.E() ? fmt(*r.E()).c_str() : "-", fmt(r.input.u_input).c_str(), fmt(r.u_num).c_str(),
                  fmt(r.quantity.data_uncertainty).c_str(), fmt(r.u_val).c_str(),
                  r.consistent ? "consistent" : "INCONSISTENT", r.regression ? "  <- regression" : "");
    out << line;
  }
  out << report.consistentCount() << " of " << report.results.size() << " quantities consistent; "
      << report.regressions() << " regressions against the recorded results\n";
  return out.str();
}

std::string reportMarkdown(const std::vector<Report>& reports, const std::vector<Case>& cases, const InputSet* inputs,
                           const std::string& notes, const std::vector<std::pair<std::string, std::string>>& figures) {
  std::ostringstream out;
  auto label = [](const Report& r) { return r.engine + (r.reading.empty() ? "" : " (" + r.reading + ")"); };
  out << "# Validation against the paper's published results\n\n"
      << "<!-- Written by `railcar validate --report docs/`; do not edit by hand: change the case files in\n"
      << "     models/validation/, models/lost_parameters.yaml, docs/validation-findings.md or the model,\n"
      << "     and run the command again. -->\n\n"
      << "Default vehicle (`models/boxcar70.yaml`), default integrators. Reproduce with "
         "`./build/railcar validate --reading truck.track_spring_lateral_offset_in=28.25 --report docs/`.\n\n";
  for (const auto& rep : reports)
    out << "* **" << label(rep) << ": " << rep.consistentCount() << " of " << rep.results.size()
        << " quantities consistent (|E| <= u_val)" << (rep.reading.empty() ? "; " + std::to_string(rep.regressions()) +
                                                                                 " regressions against the recorded results"
                                                                           : "")
        << ".**\n";
  out << "\n## Method\n\n"
      << "* The cases are data: `models/validation/*.yaml` (schema `railcar-validation-2`), one file per paper "
         "case; each quantity has the paper's value D, where the paper gives it, its data uncertainty u_D with "
         "the reason, and the verdicts recorded for each engine.\n"
      << "* In the manner of ASME V&V 20: the comparison error E = S - D (railcar minus paper) is set against the "
         "validation uncertainty u_val = " << fmt(kCoverageFactor)
      << " sqrt(u_input^2 + u_num^2 + u_D^2) (an expanded uncertainty, coverage factor " << fmt(kCoverageFactor)
      << "). A quantity is **consistent** when |E| <= u_val: the difference is within what the lost inputs, the "
         "numerics and the reading of the paper can explain. An inconsistent quantity points at a model "
         "difference larger than those. Nothing is expected to fail: every inconsistent quantity is counted as "
         "such. `railcar validate` exits non-zero only for a **regression**: a quantity recorded as consistent "
         "for an engine in its case file that no longer is (`railcar validate --record` rewrites the records).\n"
      << "* **u_input**: the lost or ambiguous parameters of `models/lost_parameters.yaml`, each with its "
         "documented range (docs/model.md, choice named in the table below), propagated by running the model "
         "on the closed-form engine (about 0.5 s per 15-s run): one at a time at each end of the range (u_i = "
         "spread/sqrt(12) for a range taken as uniform, the standard deviation over the levels for a keyword), "
         "u_oat = sqrt(sum u_i^2), and a Latin hypercube over all of them at once (sample standard deviation "
         "u_lhs); u_input = max(u_oat, u_lhs), so interactions are not lost. The same u_input (closed form) is "
         "used for the Simbody engine's verdicts: the engines agree to about 1% (docs/crosscheck.md), far "
         "less than the spreads here.\n"
      << "* **u_num**: the quantity again with the integrator tolerance (or RK4 step) divided by 10 and with "
         "half the output interval, at the case's speed: u_num = sqrt(d_tol^2 + d_out^2); for the critical "
         "speed, the sweep's grid step / sqrt(12).\n"
      << "* **u_D**: reading the 1977 report: half a unit of the last printed digit for table values, the "
         "stated range for ranges, and more for values read off a plot; the reason is in each case file and "
         "in the tables below.\n"
      << "* Metrics: `summary:/KEY` is a key of summary.json ([outputs.md](outputs.md)); `summary_max:` the "
         "largest element of a list; `sweep:critical_speed_mph` the speed of maximum roll p-p in the case's "
         "sweep (the case then runs at that speed); `spectrum:CHANNEL:...` the dominant component of the "
         "channel's amplitude spectrum after `spectrum_start_s` ([analysis.md](analysis.md)).\n\n";
  if (inputs) {
    out << "### The lost parameters and their ranges\n\n| key | range | why |\n|---|---|---|\n";
    for (const auto& p : inputs->parameters) {
      std::string range;
      if (p.discrete)
        for (const auto& l : p.levels) range += (range.empty() ? "" : " / ") + l;
      else
        range = fmt(p.low) + " .. " + fmt(p.high);
      out << "| `" << p.key << "` | " << range << " | " << p.reason << " |\n";
    }
    out << "\nLatin hypercube: " << inputs->lhs_samples << " samples, seed " << inputs->seed << ".\n\n";
  }
  if (!notes.empty()) out << notes << "\n\n";
  out << "## Results\n\n";
  for (const Case& c : cases) {
    out << "### " << c.title << "\n\n";
    out << "Case `" << c.name << "` (`" << std::filesystem::path(c.source_file).filename().string() << "`), scenario `"
        << c.scenario << "`, freight `" << c.freight_location << "`, " << fmt(c.duration_s) << " s";
    for (const auto& rep : reports)
      for (const auto& r : rep.results)
        if (r.case_name == c.name) {
          out << "; " << label(rep) << " at " << fmt(r.speed_mph) << " mph";
          break;
        }
    out << (c.speed_mph ? "" : " (the critical speeds found by the sweeps)") << ".\n\n";
    out << "| quantity | paper D +- u_D |";
    for (const auto& rep : reports) out << " " << label(rep) << ": S, E, u_val |";
    out << " u_D: why |\n|---|---|";
    for (std::size_t k = 0; k < reports.size(); ++k) out << "---|";
    out << "---|\n";
    for (const Quantity& q : c.quantities) {
      out << "| " << q.name << " (" << q.paper_source << ") | " << fmt(q.paper) << " +- " << fmt(q.data_uncertainty)
          << " |";
      for (const auto& rep : reports)
        for (const auto& r : rep.results) {
          if (r.case_name != c.name || r.quantity.name != q.name) continue;
          out << " " << (r.value ? fmt(*r.value) : std::string("none")) << ", "
              << (r.E() ? fmt(*r.E()) : std::string("-")) << ", " << fmt(r.u_val)
              << (r.consistent ? " consistent" : " **inconsistent**") << (r.regression ? " **regression**" : "") << " |";
        }
      out << " " << q.data_uncertainty_reason << " |\n";
    }
    out << "\n";
    // the budget and the sensitivities of the first report (documented readings)
    if (!reports.empty()) {
      const Report& rep = reports.front();
      out << "Uncertainty budget (" << label(rep) << "; one-at-a-time values are the quantity with that one "
          << "parameter changed, closed-form engine):\n\n| quantity | u_input (oat, lhs) | u_num | u_D | one at a time |\n"
          << "|---|---|---|---|---|\n";
      for (const auto& r : rep.results) {
        if (r.case_name != c.name) continue;
        std::string sens;
        for (const auto& s : r.input.one_at_a_time)
          sens += (sens.empty() ? "" : "; ") + s.key.substr(s.key.rfind('.') + 1) + " = " + s.value + ": " +
                  (s.result ? fmt(*s.result) : std::string("none"));
        out << "| " << r.quantity.name << " | " << fmt(r.input.u_input) << " (" << fmt(r.input.u_one_at_a_time) << ", "
            << fmt(r.input.u_hypercube) << ") | " << fmt(r.u_num) << " | " << fmt(r.quantity.data_uncertainty) << " | "
            << sens << " |\n";
      }
      out << "\n";
    }
  }
  if (!figures.empty()) {
    out << "## Figures\n\n";
    for (const auto& [path, caption] : figures) out << "![" << caption << "](" << path << ")\n\n*" << caption << "*\n\n";
  }
  return out.str();
}

void recordResults(const std::vector<Case>& cases, const std::vector<Report>& reports) {
  for (const Case& c : cases) {
    std::ifstream in(c.source_file);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    std::string current;   // the quantity whose block we are in
    for (auto& l : lines) {
      static const std::regex head("^  ([A-Za-z0-9_]+):\\s*(#.*)?$");
      std::smatch m;
      if (std::regex_match(l, m, head)) current = m[1];
      if (current.empty() || l.rfind("    recorded:", 0) != 0) continue;
      const auto q = std::find_if(c.quantities.begin(), c.quantities.end(), [&](const auto& x) { return x.name == current; });
      if (q == c.quantities.end()) continue;
      std::map<std::string, bool> rec = q->recorded;
      for (const auto& rep : reports)
        if (rep.reading.empty())
          for (const auto& r : rep.results)
            if (r.case_name == c.name && r.quantity.name == current) rec[rep.engine] = r.consistent;
      std::string text;
      for (const auto& [e, ok] : rec) text += (text.empty() ? "" : ", ") + e + ": " + (ok ? "consistent" : "inconsistent");
      l = "    recorded: {" + text + "}";
    }
    std::string all;
    for (const auto& l : lines) all += l + "\n";
    writeTextFileAtomically(c.source_file, all);
  }
}

}  // namespace railcar::validation
