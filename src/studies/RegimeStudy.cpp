#include "studies/RegimeStudy.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "core/NumberText.h"
#include "scenario/ScenarioLoader.h"
#include "validation/Parallel.h"

namespace railcar::studies {

namespace {

const char* dampingModelName(DampingModel m) {
  return m == DampingModel::Coulomb ? "coulomb" : m == DampingModel::FrictionWedge ? "friction_wedge" : "viscous";
}

Scenario caseScenario(const Regime& g, double speed_mph, const VehicleParameters& vehicle) {
  Scenario sc;
  sc.name = g.name + " at " + roundTripText(speed_mph) + " mph";
  sc.source_file = g.source_file;
  sc.speed_mph = speed_mph;
  sc.duration_s = g.durationAt(speed_mph);
  sc.output_interval_s = g.output_interval_s;
  sc.initial_equilibrium = g.initial_equilibrium;
  sc.track = g.track;
  sc.coupler = CouplerInput{0.0, 0.0};
  sc.freight = freightLocationPreset(g.freight_location, vehicle);
  try {
    applyScenarioOverrides(sc, speed_mph, sc.duration_s, "", vehicle);
  } catch (const Error& e) {
    throw InputError(g.source_file, "speeds_mph", std::string("at ") + roundTripText(speed_mph) + " mph: " + e.what());
  }
  return sc;
}

}  // namespace

/// The criterion channels at the static equilibrium on level track: on an engine of the case
/// with no track at all, since channels() applies the rail inputs of its time (a rail-joint
/// track is not level at t = 0).
StaticReference levelTrackReference(const Scenario& scenario, const VehicleParameters& vehicle, const StudyOptions& o) {
  Scenario level = scenario;
  level.track = TrackSpec{};
  auto engine = makeEngine(o.engine, vehicle, level, o.engine_settings);
  const Eigen::VectorXd y = engine->stateAtRest(engine->staticEquilibrium(RailInputs{}));
  std::vector<double> values;
  engine->channels(0.0, y, values);
  const std::vector<std::string>& names = engine->channelNames();
  StaticReference ref;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) ref.values[names[i]] = values[i];
  ref.travel_to_solid_in = vehicle.suspension.travel_to_solid_in;
  return ref;
}

StudyPlan planStudy(const Suite& suite, const VehicleParameters& vehicle, const StudyOptions& options) {
  StudyPlan plan;
  StudyResult& out = plan.result;
  out.suite = suite.name;
  out.suite_file = suite.source_file;
  out.criteria_file = suite.criteria.source_file;
  out.criteria_notice = suite.criteria.notice;
  out.vehicle = vehicle.source_file.empty() ? vehicle.name : vehicle.source_file;
  out.damping = dampingModelName(vehicle.damping.model);
  out.truck_type = vehicle.damping.truck_type == TruckType::VariableDamped ? "variable_damped" : "constant_damped";
  out.not_modeled = suite.not_modeled;
  for (std::size_t gi = 0; gi < suite.regimes.size(); ++gi) {
    const Regime& g = suite.regimes[gi];
    RegimeResult rr;
    rr.name = g.name;
    rr.description = g.description;
    rr.source_file = g.source_file;
    const std::vector<double> speeds = g.speeds.speeds();
    for (std::size_t k = 0; k < speeds.size(); ++k) {
      StudyCase c;
      c.regime = gi;
      c.index = k;
      c.scenario = caseScenario(g, speeds[k], vehicle);
      c.control = runControlFor(c.scenario, vehicle);
      if (g.run.mode == RunMode::SteadyState) {
        c.control.steady_state.enabled = true;
        c.control.steady_state.tolerance = g.run.tolerance;
        c.control.steady_state.cycles = g.run.cycles;
        c.control.steady_state.max_duration_s = g.run.max_duration_s;
        c.control.steady_state.channel = g.run.channel;
      }
      c.control.extra_dense_channels = criterionChannels();
      plan.cases.push_back(std::move(c));
      CaseResult cr;
      cr.speed_mph = speeds[k];
      rr.cases.push_back(cr);
    }
    if (g.run.mode == RunMode::SteadyState)
      checkWindows(g, suite.criteria, g.shortestRun_s(g.track.excitationWavelengthIn(vehicle.track.rail_length_in)));
    out.regimes.push_back(std::move(rr));
  }
  // the engine's own name (e.g. closedform-corrected) labels the result; an unknown name fails here
  out.engine = makeEngine(options.engine, vehicle, plan.cases.front().scenario, options.engine_settings)->name();
  out.cases = plan.cases.size();
  return plan;
}

CaseOutcome runStudyCase(const StudyPlan& plan, std::size_t i, const Suite& suite, const VehicleParameters& vehicle,
                         const StudyOptions& options, bool keep_history) {
  if (i >= plan.cases.size())
    throw Error("regime case " + std::to_string(i) + ": the study has " + std::to_string(plan.cases.size()) + " cases");
  const StudyCase& c = plan.cases[i];
  const Regime& g = suite.regimes[c.regime];
  const IntegratorOptions integrator =
      options.integrator ? *options.integrator : defaultIntegratorOptions(options.engine, vehicle.damping.model);
  const StaticReference ref = levelTrackReference(c.scenario, vehicle, options);
  auto engine = makeEngine(options.engine, vehicle, c.scenario, options.engine_settings);
  RunResult run;
  try {
    run = simulate(*engine, c.scenario, integrator, {}, c.control);
  } catch (const Error& e) {
    throw Error(g.source_file + ": at " + roundTripText(c.scenario.speed_mph) + " mph: " + e.what());
  }
  CaseOutcome outcome;
  CaseResult& cr = outcome.result;
  cr.speed_mph = c.scenario.speed_mph;
  cr.duration_s = run.dense.time().back();
  cr.evaluations = run.evaluations;
  cr.settled = !run.steady_state.requested || run.steady_state.settled;
  cr.normalized_margin = std::numeric_limits<double>::infinity();
  for (const std::string& id : g.criteria) {
    const Criterion& crit = *suite.criteria.find(id);
    CriterionResult res;
    try {
      res = evaluateCriterion(crit, run.dense, ref, run.summary_options.pp_window_s);
    } catch (const Error& e) {
      throw Error(g.source_file + ": at " + roundTripText(c.scenario.speed_mph) + " mph: " + e.what());
    }
    if (res.judged) {
      cr.pass = cr.pass && res.pass;
      if (res.normalized_margin < cr.normalized_margin) {
        cr.normalized_margin = res.normalized_margin;
        cr.governing = id;
      }
    }
    cr.criteria.push_back(res);
  }
  if (cr.governing.empty()) cr.normalized_margin = 0.0;
  if (keep_history) outcome.history = std::move(run.series);
  return outcome;
}

StudyResult assembleStudy(StudyPlan plan, std::vector<CaseOutcome> outcomes, int jobs, double wall_time_s) {
  if (outcomes.size() != plan.cases.size())
    throw Error("regime study: " + std::to_string(outcomes.size()) + " case results for " +
                std::to_string(plan.cases.size()) + " cases");
  StudyResult out = std::move(plan.result);
  // per regime: the key (normalized margin, case index) of the worst case so far
  std::vector<std::pair<double, std::size_t>> worst(out.regimes.size());
  std::vector<bool> have_worst(out.regimes.size(), false);
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const StudyCase& c = plan.cases[i];
    CaseOutcome& o = outcomes[i];
    RegimeResult& rr = out.regimes[c.regime];
    if (o.result.speed_mph != rr.cases[c.index].speed_mph)
      throw Error("regime study: case " + std::to_string(i) + " is of " + roundTripText(o.result.speed_mph) +
                  " mph, expected " + rr.name + " at " + roundTripText(rr.cases[c.index].speed_mph) + " mph");
    const std::pair<double, std::size_t> key{o.result.normalized_margin, c.index};
    if (!have_worst[c.regime] || key < worst[c.regime]) {
      worst[c.regime] = key;
      have_worst[c.regime] = true;
      rr.worst_case = c.index;
      rr.worst_history = std::move(o.history);
    }
    rr.cases[c.index] = std::move(o.result);
  }
  for (RegimeResult& rr : out.regimes) {
    for (const CaseResult& cr : rr.cases) {
      rr.pass = rr.pass && cr.pass;
      rr.judged = rr.judged || !cr.governing.empty();
    }
    out.pass = out.pass && rr.pass;
  }
  out.cases = plan.cases.size();
  out.jobs = jobs;
  out.wall_time_s = wall_time_s;
  return out;
}

std::string caseOutcomeJson(const CaseOutcome& o) {
  using nlohmann::json;
  const CaseResult& c = o.result;
  json j = {{"speed_mph", c.speed_mph}, {"pass", c.pass}, {"governing", c.governing},
            {"normalized_margin", c.normalized_margin}, {"duration_s", c.duration_s}, {"settled", c.settled},
            {"evaluations", c.evaluations}};
  j["criteria"] = json::array();
  for (const CriterionResult& r : c.criteria)
    j["criteria"].push_back({{"id", r.id}, {"value", r.value}, {"unit", r.unit}, {"component", r.component},
                             {"time_s", r.time_s}, {"limit", r.limit ? json(*r.limit) : json(nullptr)},
                             {"lower_limit", r.lower_limit}, {"margin", r.margin},
                             {"normalized_margin", r.normalized_margin}, {"judged", r.judged}, {"pass", r.pass}});
  json h = {{"names", o.history.channelNames()}, {"time_s", o.history.time()}, {"columns", json::array()}};
  for (std::size_t k = 0; k < o.history.channelNames().size(); ++k) h["columns"].push_back(o.history.column(k));
  j["history"] = h;
  return j.dump();   // nlohmann writes the shortest text that reads back to the same double
}

CaseOutcome caseOutcomeFromJson(const std::string& text) {
  CaseOutcome o;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    CaseResult& c = o.result;
    c.speed_mph = j.at("speed_mph").get<double>();
    c.pass = j.at("pass").get<bool>();
    c.governing = j.at("governing").get<std::string>();
    c.normalized_margin = j.at("normalized_margin").get<double>();
    c.duration_s = j.at("duration_s").get<double>();
    c.settled = j.at("settled").get<bool>();
    c.evaluations = j.at("evaluations").get<long>();
    for (const nlohmann::json& x : j.at("criteria")) {
      CriterionResult r;
      r.id = x.at("id").get<std::string>();
      r.value = x.at("value").get<double>();
      r.unit = x.at("unit").get<std::string>();
      r.component = x.at("component").get<std::string>();
      r.time_s = x.at("time_s").get<double>();
      if (!x.at("limit").is_null()) r.limit = x.at("limit").get<double>();
      r.lower_limit = x.at("lower_limit").get<bool>();
      r.margin = x.at("margin").get<double>();
      r.normalized_margin = x.at("normalized_margin").get<double>();
      r.judged = x.at("judged").get<bool>();
      r.pass = x.at("pass").get<bool>();
      c.criteria.push_back(std::move(r));
    }
    const nlohmann::json& h = j.at("history");
    const auto names = h.at("names").get<std::vector<std::string>>();
    const auto time = h.at("time_s").get<std::vector<double>>();
    const auto columns = h.at("columns").get<std::vector<std::vector<double>>>();
    o.history = TimeSeries(names);
    std::vector<double> row(names.size());
    for (std::size_t i = 0; i < time.size(); ++i) {
      for (std::size_t k = 0; k < names.size(); ++k) row[k] = columns.at(k).at(i);
      o.history.append(time[i], row);
    }
  } catch (const std::exception& e) {
    throw Error(std::string("regime case result: not a case outcome (") + e.what() + ")");
  }
  return o;
}

StudyResult runStudy(const Suite& suite, const VehicleParameters& vehicle, const StudyOptions& options,
                     const StudyProgress& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  StudyPlan plan = planStudy(suite, vehicle, options);
  const std::size_t n = plan.cases.size();
  std::vector<CaseOutcome> outcomes(n);
  std::mutex mutex;
  std::size_t done = 0;
  validation::parallelFor(n, options.jobs, [&](std::size_t i) {
    outcomes[i] = runStudyCase(plan, i, suite, vehicle, options);
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (progress) progress(done, n);
  });
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = static_cast<int>(std::min<std::size_t>(n, options.jobs > 0 ? options.jobs : hw));
  return assembleStudy(std::move(plan), std::move(outcomes), jobs,
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
}

nlohmann::json studyJson(const StudyResult& r, const Suite& suite) {
  using nlohmann::json;
  json j;
  j["schema"] = "railcar-regimes-results-1";
  j["suite"] = r.suite;
  j["suite_file"] = r.suite_file;
  j["criteria_file"] = r.criteria_file;
  j["notice"] = r.criteria_notice;
  j["vehicle"] = r.vehicle;
  j["engine"] = r.engine;
  j["damping"] = r.damping;
  j["truck_type"] = r.truck_type;
  j["verdict"] = r.pass ? "pass" : "fail";
  j["cases"] = r.cases;
  j["criteria"] = json::object();
  for (const Criterion& c : suite.criteria.criteria) {
    const QuantityDefinition* q = findQuantity(c.quantity);
    json d = {{"quantity", c.quantity}, {"evaluation", evaluationName(c.evaluation)},
              {"unit", c.evaluation == Evaluation::LongestInterval ? "s" : q->unit},
              {"limit", c.limit ? json(*c.limit) : json(nullptr)},
              {"limit_type", isLowerLimit(c.evaluation) ? "lower" : "upper"}, {"source", c.source}};
    if (needsWindow(c.evaluation) || c.window_s > 0.0) d["window_s"] = c.window_s;
    if (q->needs_vertical_floor) d["v_floor_fraction"] = c.v_floor_fraction;
    j["criteria"][c.id] = d;
  }
  j["regimes"] = json::array();
  for (std::size_t gi = 0; gi < r.regimes.size(); ++gi) {
    const RegimeResult& g = r.regimes[gi];
    const Regime& reg = suite.regimes[gi];
    json jr;
    jr["name"] = g.name;
    jr["file"] = g.source_file;
    jr["description"] = g.description;
    jr["criteria"] = reg.criteria;
    jr["verdict"] = !g.judged ? "reported" : g.pass ? "pass" : "fail";
    const CaseResult& w = g.cases[g.worst_case];
    jr["worst_speed_mph"] = w.speed_mph;
    jr["governing_criterion"] = w.governing.empty() ? json(nullptr) : json(w.governing);
    jr["worst_normalized_margin"] = w.governing.empty() ? json(nullptr) : json(w.normalized_margin);
    jr["governing"] = nullptr;   // the governing criterion at the worst speed: value, limit, margin
    for (std::size_t k = 0; k < w.criteria.size(); ++k)
      if (reg.criteria[k] == w.governing)
        jr["governing"] = {{"criterion", w.governing}, {"value", w.criteria[k].value}, {"unit", w.criteria[k].unit},
                           {"component", w.criteria[k].component}, {"limit", *w.criteria[k].limit},
                           {"margin", w.criteria[k].margin}, {"pass", w.criteria[k].pass}};
    json speeds = json::array();
    for (const CaseResult& c : g.cases) {
      json jc;
      jc["speed_mph"] = c.speed_mph;
      jc["pass"] = c.pass;
      jc["governing_criterion"] = c.governing.empty() ? json(nullptr) : json(c.governing);
      jc["duration_s"] = c.duration_s;
      jc["settled"] = c.settled;
      jc["force_evaluations"] = c.evaluations;
      jc["criteria"] = json::object();
      for (std::size_t k = 0; k < c.criteria.size(); ++k) {
        json x = criterionResultJson(c.criteria[k], *suite.criteria.find(reg.criteria[k]));
        x.erase("id");
        jc["criteria"][reg.criteria[k]] = x;
      }
      speeds.push_back(jc);
    }
    jr["speeds"] = speeds;
    j["regimes"].push_back(jr);
  }
  j["not_modeled"] = json::array();
  for (const NotModeled& n : r.not_modeled) j["not_modeled"].push_back({{"regime", n.regime}, {"reason", n.reason}});
  if (r.verification) j["verification"] = regimeVerificationJson(*r.verification);
  j["jobs"] = r.jobs;
  j["wall_time_s"] = r.wall_time_s;
  return j;
}

}  // namespace railcar::studies
