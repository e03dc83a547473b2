#include "scenario/ScenarioLoader.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/DataDirectory.h"
#include "core/YamlReader.h"
#include "scenario/FreightElements.h"
#include "track/TrackSpecLoader.h"
#include "scenario/ScenarioBounds.h"

namespace railcar {

namespace fs = std::filesystem;

namespace {

using yaml::YamlMap;

constexpr const char* kSchema = "railcar-scenario-1";
constexpr const char* kFreightLocationKey = "freight_location";

/// Section 7.2: "4 ft above the center of gravity of the car body".
constexpr double kRoofFreightAboveCg_in = 48.0;

bool isRegularFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string scenariosDirectory() { return modelsDirectory() + "/scenarios"; }

bool isFreightLocationPreset(const std::string& name) {
  const std::vector<std::string> names = freightLocationPresetNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// A preset name, or a mapping with exactly lateral_in, longitudinal_in, vertical_in.
FreightLocation readFreightLocation(YamlMap& root, const VehicleParameters& vehicle) {
  const std::optional<YAML::Node> node = root.value(kFreightLocationKey);
  if (!node) return {};
  if (node->IsMap()) {
    return root.section(kFreightLocationKey, [](YamlMap& m) {
      FreightLocation f{};
      f.name = "custom";
      f.lateral_in = m.number("lateral_in", yaml::Bound::Finite, "in");
      f.longitudinal_in = m.number("longitudinal_in", yaml::Bound::Finite, "in");
      f.vertical_in = m.number("vertical_in", yaml::Bound::Finite, "in");
      return f;
    });
  }
  if (node->IsScalar() && isFreightLocationPreset(node->Scalar()))
    return freightLocationPreset(node->Scalar(), vehicle);
  root.reportError(kFreightLocationKey,
                   "expected one of: " + yaml::joinNames(freightLocationPresetNames()) +
                       ", or a mapping with keys lateral_in, longitudinal_in, vertical_in; got " +
                       yaml::describe(*node));
  return {};
}

CouplerInput readCouplerInput(YamlMap& m) {
  CouplerInput c{};
  c.amplitude_in = m.nonNegative("amplitude_in", "in");
  c.frequency_hz = m.nonNegative("frequency_hz", "Hz");
  return c;
}

/// Relations between values that no single range can express.
void checkScenario(const Scenario& s) {
  if (s.output_interval_s > s.duration_s)
    throw InputError(s.source_file, "output_interval_s",
                     "expected a positive number (s) no greater than duration_s = " +
                         yaml::formatNumber(s.duration_s) + ", got " +
                         yaml::formatNumber(s.output_interval_s));
  if (const auto problem = scenario_bounds::outputSizeProblem(s.duration_s, s.output_interval_s))
    throw InputError(s.source_file, "duration_s", *problem + " (raise output_interval_s or shorten the run)");
  if (s.coupler.amplitude_in > 0.0 && !(s.coupler.frequency_hz > 0.0))
    throw InputError(s.source_file, "coupler.frequency_hz",
                     "expected a positive number (Hz) when coupler.amplitude_in > 0, got " +
                         yaml::formatNumber(s.coupler.frequency_hz));
}

[[noreturn]] void throwOptionError(const std::string& argument, const std::string& expected,
                                   double value) {
  throw ArgumentError(argument, "expected " + expected + ", got " + yaml::formatNumber(value));
}

}  // namespace

std::string modelsDirectory() {
  const char* dir = std::getenv("RAILCAR_MODELS_DIR");
  if (dir != nullptr && *dir != '\0') return dir;
  const std::string data = dataDirectory();
  if (data.empty())
    throw Error("the models folder was not found (no share/railcar/models next to the program or its "
                "installation prefix): set RAILCAR_MODELS_DIR to it (docs/library.md)");
  // the real folder (a build tree's models/ is a link to the source tree's), so that files and
  // messages name the same paths from any binary
  std::error_code ec;
  const fs::path models = fs::canonical(fs::path(data) / "models", ec);
  return ec ? data + "/models" : models.string();
}

std::string tracksDirectory() { return modelsDirectory() + "/tracks"; }

std::string resolveVehiclePath(const std::string& arg) {
  return arg.empty() ? modelsDirectory() + "/boxcar70.yaml" : arg;
}

std::vector<std::string> availableScenarioNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(scenariosDirectory(), ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml" && it->is_regular_file(ec))
      names.push_back(it->path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolveScenarioPath(const std::string& name_or_path) {
  if (isRegularFile(name_or_path)) return name_or_path;
  const bool bare_name = !name_or_path.empty() && name_or_path.find('/') == std::string::npos;
  if (bare_name) {
    const std::string candidate = scenariosDirectory() + "/" + name_or_path + ".yaml";
    if (isRegularFile(candidate)) return candidate;
  }
  const std::vector<std::string> names = availableScenarioNames();
  const std::string available = names.empty() ? "none" : yaml::joinNames(names);
  if (bare_name)
    throw Error("scenario \"" + name_or_path + "\": no such file and no such scenario in " +
                scenariosDirectory() + " (available: " + available + ")");
  throw Error("scenario \"" + name_or_path + "\": no such file (scenarios in " +
              scenariosDirectory() + ": " + available + ")");
}

std::vector<std::string> freightLocationPresetNames() { return {"cg", "roof", "front_floor"}; }

FreightLocation freightLocationPreset(const std::string& name, const VehicleParameters& vehicle) {
  if (name == "cg") return {"cg", 0.0, 0.0, 0.0};
  if (name == "roof") return {"roof", 0.0, 0.0, kRoofFreightAboveCg_in};
  if (name == "front_floor")
    return {"front_floor", 0.0, vehicle.output_points.end_from_cg_in,
            -vehicle.output_points.floor_below_cg_in};
  throw Error("unknown freight location \"" + name +
              "\" (expected one of: " + yaml::joinNames(freightLocationPresetNames()) + ")");
}

Scenario loadScenario(const std::string& path, const VehicleParameters& vehicle) {
  const YAML::Node doc = yaml::loadYamlFile(path);
  YamlMap root = YamlMap::document(doc, path);
  root.requireSchema(kSchema);
  Scenario s{};
  s.source_file = path;
  s.name = root.string("name");
  s.speed_mph = root.inRange("speed_mph", scenario_bounds::kSpeed);
  s.duration_s = root.inRange("duration_s", scenario_bounds::kDuration);
  s.output_interval_s = root.inRange("output_interval_s", scenario_bounds::kOutputInterval);
  s.initial_equilibrium = root.choice<InitialEquilibrium>(
      "initial_equilibrium",
      {{"track_at_start", InitialEquilibrium::TrackAtStart}, {"level_track", InitialEquilibrium::LevelTrack}});
  if (doc.IsMap() && doc["freight_elements"]) {   // several freight elements (scenario/FreightElements.h)
    s.freight_elements = readFreightElements(root);
    if (doc[kFreightLocationKey] && root.value(kFreightLocationKey))
      root.reportError(kFreightLocationKey, "give either freight_location (the paper's one freight element) or "
                                            "freight_elements, not both");
    if (!s.freight_elements.empty()) s.freight = s.freight_elements.front().location;
  } else {
    s.freight = readFreightLocation(root, vehicle);
  }
  s.track = readTrackValue(root, "track", tracksDirectory());
  s.coupler = root.section("coupler", readCouplerInput);
  root.finish();
  checkScenario(s);
  return s;
}

void applyScenarioOverrides(Scenario& scenario, std::optional<double> speed_mph,
                            std::optional<double> duration_s,
                            const std::string& freight_location_name_or_empty,
                            const VehicleParameters& vehicle) {
  // Check everything first, so that a bad option leaves the scenario untouched.
  if (speed_mph && !scenario_bounds::kSpeed.contains(*speed_mph))
    throwOptionError("speed_mph", scenario_bounds::kSpeed.expected(), *speed_mph);
  if (duration_s) {
    if (!scenario_bounds::kDuration.contains(*duration_s))
      throwOptionError("duration_s", scenario_bounds::kDuration.expected(), *duration_s);
    if (scenario.output_interval_s > *duration_s)
      throwOptionError("duration_s",
                       "a number no less than the scenario's output_interval_s = " +
                           yaml::formatNumber(scenario.output_interval_s),
                       *duration_s);
    if (const auto problem = scenario_bounds::outputSizeProblem(*duration_s, scenario.output_interval_s))
      throw ArgumentError("duration_s", *problem + " (shorten the run or raise the scenario's output_interval_s)");
  }
  std::optional<FreightLocation> freight;
  if (!freight_location_name_or_empty.empty() && !scenario.freight_elements.empty())
    throw ArgumentError("freight_location", "the scenario " + scenario.source_file +
                " lists freight_elements; their locations are given there");
  if (!freight_location_name_or_empty.empty()) {
    if (!isFreightLocationPreset(freight_location_name_or_empty))
      throw ArgumentError("freight_location", "expected one of: " +
                  yaml::joinNames(freightLocationPresetNames()) + "; got \"" +
                  freight_location_name_or_empty + "\"");
    freight = freightLocationPreset(freight_location_name_or_empty, vehicle);
  }

  if (speed_mph) scenario.speed_mph = *speed_mph;
  if (duration_s) scenario.duration_s = *duration_s;
  if (freight) scenario.freight = *freight;
}

}  // namespace railcar
