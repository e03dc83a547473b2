#include "studies/SuiteFiles.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "analysis/Sweep.h"
#include "core/NumberText.h"
#include "core/Units.h"
#include "output/Channels.h"
#include "core/YamlReader.h"
#include "scenario/ScenarioBounds.h"
#include "scenario/ScenarioLoader.h"
#include "track/TrackSpecLoader.h"

namespace railcar::studies {

namespace fs = std::filesystem;
using yaml::YamlMap;

namespace {

constexpr const char* kCriteriaSchema = "railcar-criteria-1";
constexpr const char* kRegimeSchema = "railcar-regime-1";
constexpr const char* kSuiteSchema = "railcar-suite-1";

// Ranges of the study keys (docs/regimes.md "Files").
const NumberRange kWindow{0.0, 60.0, "s", "a criterion's window"};
const NumberRange kFloorFraction{1e-3, 1.0, "", "the floor of V as a fraction of the static V"};
const NumberRange kStep{0.01, 150.0, "mph", ""};
const NumberRange kTolerance{1e-4, 0.5, "", "relative change of the per-cycle amplitude"};
const NumberRange kCycles{2, 100, "", "", true};
const NumberRange kDistance{1.0, 52800.0, "ft", "at most 10 miles"};
const NumberRange kSettle{0.0, 600.0, "s", ""};


std::vector<std::string> namesIn(const std::string& dir) {
  std::vector<std::string> n;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") n.push_back(e.path().stem().string());
  std::sort(n.begin(), n.end());
  return n;
}

/// A bare name (models/KIND/NAME.yaml) or a path (relative to `base_file`'s folder); nullopt
/// and an error recorded on `key` when no such file exists.
std::optional<std::string> resolve(YamlMap& m, const std::string& key, const std::string& text,
                                   const std::string& kind) {
  std::string path;
  if (text.find('/') == std::string::npos && fs::path(text).extension() != ".yaml") {
    path = modelsDirectory() + "/" + kind + "/" + text + ".yaml";
  } else {
    path = fs::path(text).is_absolute() ? text : (fs::path(m.file()).parent_path() / text).string();
  }
  if (fs::is_regular_file(path)) return path;
  m.reportError(key, "expected a file or a name in " + modelsDirectory() + "/" + kind + " (" +
                         yaml::joinNames(namesIn(modelsDirectory() + "/" + kind)) + "), got \"" + text + "\"");
  return std::nullopt;
}

/// The node and its children in flow style ({a: 1, b: [2, 3]}), for one-line re-emission.
void setFlowStyle(YAML::Node node) {
  if (node.IsMap() || node.IsSequence()) node.SetStyle(YAML::EmitterStyle::Flow);
  if (node.IsMap())
    for (auto it = node.begin(); it != node.end(); ++it) setFlowStyle(it->second);
  if (node.IsSequence())
    for (auto it = node.begin(); it != node.end(); ++it) setFlowStyle(*it);
}

std::vector<std::string> stringList(YamlMap& m, const std::string& key) {
  std::vector<std::string> out;
  const std::optional<YAML::Node> node = m.value(key);
  if (!node) return out;
  if (!node->IsSequence() || node->size() == 0) {
    m.reportError(key, "expected a non-empty list of names, got " + yaml::describe(*node));
    return out;
  }
  for (const YAML::Node& item : *node) {
    if (!item.IsScalar() || item.Scalar().empty()) {
      m.reportError(key, "expected a list of names, got an item " + yaml::describe(item));
      return out;
    }
    out.push_back(item.Scalar());
  }
  return out;
}

Criterion readCriterion(const std::string& id, YamlMap& m) {
  Criterion c;
  c.id = id;
  std::vector<std::pair<std::string, std::string>> quantities;
  for (const auto& q : criterionQuantities()) quantities.emplace_back(q.name, q.name);
  c.quantity = m.choice("quantity", quantities);
  c.evaluation = m.choice("evaluation", evaluationKeywords());
  const QuantityDefinition* q = findQuantity(c.quantity);
  if (q && std::find(q->evaluations.begin(), q->evaluations.end(), c.evaluation) == q->evaluations.end()) {
    std::vector<std::string> names;
    for (Evaluation e : q->evaluations) names.push_back(evaluationName(e));
    m.reportError("evaluation", "expected one of " + yaml::joinNames(names) + " for quantity " + c.quantity +
                                    ", got \"" + evaluationName(c.evaluation) + "\"");
  }
  if (needsWindow(c.evaluation)) {
    c.window_s = m.inRange("window_s", kWindow);
    if (c.window_s <= 0.0) m.reportError("window_s", "expected a positive window for " + evaluationName(c.evaluation));
  } else if (c.evaluation == Evaluation::PeakToPeak) {
    if (m.has("window_s")) c.window_s = m.inRange("window_s", kWindow);
  }
  if (q && q->needs_vertical_floor) c.v_floor_fraction = m.inRange("v_floor_fraction", kFloorFraction);
  const std::optional<YAML::Node> limit = m.value("limit");
  if (limit) {
    if (limit->IsScalar() && limit->Scalar() == "none") {
      c.limit.reset();
    } else if (const std::optional<double> v = yaml::parseNumber(*limit); v && std::isfinite(*v)) {
      c.limit = *v;
    } else {
      m.reportError("limit", "expected a number or none (reported, not judged), got " + yaml::describe(*limit));
    }
  }
  c.source = m.string("source");
  if (m.has("description")) c.description = m.string("description");
  return c;
}

RegimeRun readRun(YamlMap& m) {
  RegimeRun r;
  r.mode = m.choice<RunMode>("mode", {{"steady_state", RunMode::SteadyState},
                                      {"duration", RunMode::Duration},
                                      {"distance", RunMode::Distance}});
  if (r.mode == RunMode::Duration) r.duration_s = m.inRange("duration_s", scenario_bounds::kDuration);
  if (r.mode == RunMode::Distance) {
    r.distance_ft = m.inRange("distance_ft", kDistance);
    r.settle_s = m.inRange("settle_s", kSettle);
  }
  if (r.mode == RunMode::SteadyState) {
    std::vector<std::pair<std::string, std::string>> names;
    for (const std::string& c : channels::standardNames()) names.emplace_back(c, c);
    r.channel = m.choice("channel", names);
    r.tolerance = m.inRange("tolerance", kTolerance);
    r.cycles = static_cast<int>(m.inRange("cycles", kCycles));
    r.max_duration_s = m.inRange("max_duration_s", scenario_bounds::kDuration);
  }
  return r;
}

SpeedRange readSpeeds(YamlMap& m) {
  SpeedRange s;
  s.min_mph = m.inRange("min", scenario_bounds::kSpeed);
  s.max_mph = m.inRange("max", scenario_bounds::kSpeed);
  s.step_mph = m.inRange("step", kStep);
  if (s.max_mph < s.min_mph)
    m.reportError("max", "expected a speed no less than min (" + yaml::formatNumber(s.min_mph) +
                             " mph): the speed range is empty, got " + yaml::formatNumber(s.max_mph));
  else if ((s.max_mph - s.min_mph) / s.step_mph + 1.0 > static_cast<double>(analysis::kMaxSweepRuns))
    m.reportError("step", "expected at most " + std::to_string(analysis::kMaxSweepRuns) + " speeds, got " +
                              roundTripText(std::floor((s.max_mph - s.min_mph) / s.step_mph) + 1.0));
  return s;
}

}  // namespace

const Criterion* CriteriaSet::find(const std::string& id) const {
  for (const Criterion& c : criteria)
    if (c.id == id) return &c;
  return nullptr;
}

std::vector<double> SpeedRange::speeds() const {
  return analysis::parseSpeeds(roundTripText(min_mph) + ":" + roundTripText(max_mph) + ":" + roundTripText(step_mph),
                               "speeds_mph");
}

double Regime::durationAt(double speed_mph) const {
  switch (run.mode) {
    case RunMode::Duration: return run.duration_s;
    case RunMode::Distance: return run.distance_ft * units::kInPerFt / (speed_mph * units::kInPerSecPerMph) + run.settle_s;
    case RunMode::SteadyState: return run.max_duration_s;
  }
  return run.duration_s;
}

double Regime::shortestRun_s(double wavelength_in) const {
  if (run.mode == RunMode::SteadyState) return (run.cycles + 1) * wavelength_in / (speeds.max_mph * units::kInPerSecPerMph);
  return std::min(durationAt(speeds.min_mph), durationAt(speeds.max_mph));
}

CriteriaSet loadCriteria(const std::string& path) {
  YamlMap root = YamlMap::document(yaml::loadYamlFile(path), path);
  root.requireSchema(kCriteriaSchema);
  CriteriaSet set;
  set.source_file = path;
  set.name = root.string("name");
  set.notice = root.string("notice");
  for (auto& [id, m] : root.entries("criteria")) {
    set.criteria.push_back(readCriterion(id, m));
    m.finish();
  }
  if (set.criteria.empty()) root.reportError("criteria", "expected at least one criterion");
  root.finish();
  return set;
}

Regime loadRegime(const std::string& path, const CriteriaSet* criteria) {
  YamlMap root = YamlMap::document(yaml::loadYamlFile(path), path);
  root.requireSchema(kRegimeSchema);
  Regime r;
  r.source_file = path;
  r.name = root.string("name");
  if (root.has("description")) r.description = root.string("description");
  if (const std::optional<YAML::Node> t = root.value("track")) {
    YAML::Node flow = YAML::Clone(*t);
    setFlowStyle(flow);
    YAML::Emitter e;
    e << flow;
    r.track_yaml = e.c_str();
  }
  r.track = readTrackValue(root, "track", tracksDirectory());
  r.speeds = root.section("speeds_mph", readSpeeds);
  r.run = root.section("run", readRun);
  r.output_interval_s = root.inRange("output_interval_s", scenario_bounds::kOutputInterval);
  r.freight_location = root.choice<std::string>("freight_location", {{"cg", "cg"}, {"roof", "roof"},
                                                                     {"front_floor", "front_floor"}});
  r.initial_equilibrium = root.choice<InitialEquilibrium>(
      "initial_equilibrium", {{"track_at_start", InitialEquilibrium::TrackAtStart},
                              {"level_track", InitialEquilibrium::LevelTrack}});
  r.criteria = stringList(root, "criteria");
  root.finish();   // the file's own keys first; then what needs the criteria file
  if (r.run.mode == RunMode::SteadyState && !r.track.periodic())
    throw InputError(path, "run.mode",
                     "expected duration or distance: steady_state needs a periodic track (rail joints without a "
                     "ramp, an end or a number of cycles)");
  if (criteria) {
    std::set<std::string> seen;
    for (const std::string& id : r.criteria) {
      const Criterion* c = criteria->find(id);
      std::vector<std::string> ids;
      for (const Criterion& k : criteria->criteria) ids.push_back(k.id);
      if (!c)
        throw InputError(path, "criteria", "expected criteria of " + criteria->source_file + " (" +
                                               yaml::joinNames(ids) + "), got \"" + id + "\"");
      if (!seen.insert(id).second) throw InputError(path, "criteria", "criterion \"" + id + "\" is listed twice");
    }
    // steady state: checked by the study, which knows the vehicle's rail length
    if (r.run.mode != RunMode::SteadyState) checkWindows(r, *criteria, r.shortestRun_s(0.0));
  }
  return r;
}

void checkWindows(const Regime& r, const CriteriaSet& criteria, double shortest) {
  for (const std::string& id : r.criteria) {
    const Criterion* c = criteria.find(id);
    if (c && c->window_s > shortest)
      throw InputError(r.source_file, "criteria",
                       "criterion " + id + " has a window of " + roundTripText(c->window_s) + " s (" +
                           criteria.source_file + ": criteria." + id + ".window_s), longer than this regime's "
                           "shortest run (" + roundTripText(shortest) + " s)");
  }
}

Suite loadSuite(const std::string& path) {
  YamlMap root = YamlMap::document(yaml::loadYamlFile(path), path);
  root.requireSchema(kSuiteSchema);
  Suite s;
  s.source_file = path;
  s.name = root.string("name");
  if (root.has("description")) s.description = root.string("description");
  const std::string criteria_name = root.string("criteria");
  const std::vector<std::string> regimes = stringList(root, "regimes");
  if (const std::optional<YAML::Node> nm = root.value("not_modeled")) {
    if (!nm->IsSequence()) {
      root.reportError("not_modeled", "expected a list of {regime, reason} (may be empty: []), got " + yaml::describe(*nm));
    } else {
      std::size_t i = 0;
      for (const YAML::Node& item : *nm) {
        YamlMap m = YamlMap::nested(item, path, "not_modeled[" + std::to_string(i++) + "]");
        NotModeled n;
        n.regime = m.string("regime");
        n.reason = m.string("reason");
        m.finish();
        s.not_modeled.push_back(n);
      }
    }
  }
  std::optional<std::string> criteria_path = resolve(root, "criteria", criteria_name, "criteria");
  std::vector<std::string> regime_paths;
  for (const std::string& name : regimes)
    if (std::optional<std::string> p = resolve(root, "regimes", name, "regimes")) regime_paths.push_back(*p);
  root.finish();
  s.criteria = loadCriteria(*criteria_path);
  std::set<std::string> names;
  for (const std::string& p : regime_paths) {
    s.regimes.push_back(loadRegime(p, &s.criteria));
    if (!names.insert(s.regimes.back().name).second)
      throw InputError(path, "regimes", "regime name \"" + s.regimes.back().name + "\" appears twice");
  }
  return s;
}

std::string regimeYaml(const Regime& r) {
  std::ostringstream o;
  auto num = [](double v) { return yaml::formatNumber(v); };
  o << "schema: " << kRegimeSchema << "\n";
  o << "name: " << r.name << "\n";
  if (!r.description.empty()) o << "description: \"" << r.description << "\"\n";
  o << "track: " << r.track_yaml << "\n";
  o << "speeds_mph: {min: " << num(r.speeds.min_mph) << ", max: " << num(r.speeds.max_mph)
    << ", step: " << num(r.speeds.step_mph) << "}\n";
  o << "run: {mode: ";
  switch (r.run.mode) {
    case RunMode::Duration: o << "duration, duration_s: " << num(r.run.duration_s); break;
    case RunMode::Distance:
      o << "distance, distance_ft: " << num(r.run.distance_ft) << ", settle_s: " << num(r.run.settle_s);
      break;
    case RunMode::SteadyState:
      o << "steady_state, channel: " << r.run.channel << ", tolerance: " << num(r.run.tolerance) << ", cycles: " << r.run.cycles
        << ", max_duration_s: " << num(r.run.max_duration_s);
      break;
  }
  o << "}\n";
  o << "output_interval_s: " << num(r.output_interval_s) << "\n";
  o << "freight_location: " << r.freight_location << "\n";
  o << "initial_equilibrium: "
    << (r.initial_equilibrium == InitialEquilibrium::LevelTrack ? "level_track" : "track_at_start") << "\n";
  o << "criteria: [";
  for (std::size_t i = 0; i < r.criteria.size(); ++i) o << (i ? ", " : "") << r.criteria[i];
  o << "]\n";
  return o.str();
}

}  // namespace railcar::studies
