// The C++ half of `import railcar` (docs/python.md): pybind11 bindings of the library's loaders,
// runs and analyses. The Python package (python/railcar/__init__.py) checks the types of what a
// user passes, names the keyword in its messages and wraps these functions; this module does the
// work with the command line's own functions (app/CommonOptions.h, app/RunReports.h), so a
// result equals the CLI's to the last digit.
//
// Conventions: documents (summaries, reports) cross as JSON text (nlohmann's shortest round-trip
// numbers, parsed by Python's json: the same doubles); time series as NumPy arrays. Every
// railcar::Error becomes railcar.Error (a ValueError) with the CLI's message. The GIL is released
// while engines are built and run, so Python threads run cases in parallel.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "analysis/Compare.h"
#include "analysis/Modes.h"
#include "analysis/Spectrum.h"
#include "analysis/Sweep.h"
#include "app/CommonOptions.h"
#include "app/DampingCommand.h"
#include "app/OptionBounds.h"
#include "app/RunReports.h"
#include "core/Error.h"
#include "core/NumberText.h"
#include "model/VehicleLoader.h"
#include "scenario/ScenarioBounds.h"
#include "scenario/ScenarioLoader.h"
#include "engines/EngineRegistry.h"
#include "sim/Simulation.h"
#include "track/TrackSpecLoader.h"
#include "validation/ParameterSpace.h"

namespace py = pybind11;

namespace railcar::python {

namespace {

/// A loaded vehicle: immutable, shared by every run that uses it.
struct Vehicle {
  std::shared_ptr<const VehicleParameters> p;
};

/// A loaded scenario with the vehicle it was loaded for (freight presets depend on it).
struct ScenarioHandle {
  std::shared_ptr<const Scenario> s;
};

/// The options of a run, as the Python keywords give them (checked here with the CLI's ranges).
struct RunOptions {
  std::string engine = "simbody";
  std::string closedform_variant = "paper";
  std::string integrator = "dopri5";
  std::optional<double> step_s;
  std::optional<double> rtol;
  std::optional<double> settle_tolerance;
  int settle_cycles = 5;
  double max_duration_s = 120.0;
  std::string settle_channel = "carbody_roll_deg";
};

void checkEngine(const std::string& engine, const std::string& key) {
  const auto& names = engineNames();
  if (std::find(names.begin(), names.end(), engine) != names.end()) return;
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw Error(key + ": expected one of " + list + ", got '" + engine + "'");
}

void checkRange(const std::string& key, std::optional<double> v, const NumberRange& range) {
  if (v && !range.contains(*v)) throw Error(key + ": expected " + range.expected() + ", got " + roundTripText(*v));
}

app::Loaded loaded(const Vehicle& v, const ScenarioHandle& s) { return app::Loaded{*v.p, *s.s}; }

app::IntegratorChoice integratorChoice(const RunOptions& o) {
  if (o.integrator != "rk4" && o.integrator != "dopri5")
    throw Error("integrator: expected rk4 or dopri5, got '" + o.integrator + "'");
  checkRange("step_s", o.step_s, app::option_bounds::kStep);
  checkRange("rtol", o.rtol, app::option_bounds::kRtol);
  app::IntegratorChoice c;
  c.method = o.integrator;
  if (o.step_s) c.step_s = *o.step_s;
  c.rtol = o.rtol;
  return c;
}

EngineSettings engineSettings(const RunOptions& o) {
  app::ModelOptions m;
  m.closedform_variant = o.closedform_variant;
  return app::engineSettings(m);
}

SteadyStateOptions steadyState(const RunOptions& o) {
  app::SteadyStateChoice c;
  c.tolerance = o.settle_tolerance;
  c.cycles = o.settle_cycles;
  c.max_duration_s = o.max_duration_s;
  c.channel = o.settle_channel;
  return app::steadyStateOptions(c);
}

py::array_t<double> vectorArray(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// The channels of a series as a (samples x channels) array.
py::array_t<double> channelMatrix(const TimeSeries& ts) {
  const auto rows = static_cast<py::ssize_t>(ts.size());
  const auto cols = static_cast<py::ssize_t>(ts.channelNames().size());
  py::array_t<double> a({rows, cols});
  auto m = a.mutable_unchecked<2>();
  for (py::ssize_t j = 0; j < cols; ++j) {
    const auto& c = ts.column(static_cast<std::size_t>(j));
    for (py::ssize_t i = 0; i < rows; ++i) m(i, j) = c[static_cast<std::size_t>(i)];
  }
  return a;
}

/// A finished run and its documents, all computed without the GIL.
struct Finished {
  std::string engine_name;
  RunResult result;
  std::string summary_text;   // summary.json's text (dump(2) and a newline, as `railcar run` writes it)
  std::string row_text;       // its sweep row as JSON (sweepJson's keys and integer counts)
};

/// Builds the engine and runs it, as `railcar run` does, and makes its documents; call without the GIL.
Finished runCase(const app::Loaded& l, const RunOptions& o, const app::IntegratorChoice& choice,
                 const EngineSettings& settings, const SteadyStateOptions& steady) {
  Finished f;
  auto engine = makeEngine(o.engine, l.vehicle, l.scenario, settings);
  const IntegratorOptions io = app::integratorOptions(choice, o.engine);
  RunControl control = runControlFor(l.scenario, l.vehicle);
  control.steady_state = steady;
  f.result = simulate(*engine, l.scenario, io, {}, control);
  f.engine_name = engine->name();
  const nlohmann::json summary = summarizeRun(f.result);   // once: it refines extrema and filters
  f.summary_text = app::runSummaryDocument(l, *engine, o.integrator, io, f.result, summary).dump(2) + "\n";
  analysis::SweepResult one;
  one.rows.push_back(analysis::sweepRowOf(l.scenario.speed_mph, f.result, summary));
  f.row_text = analysis::sweepJson(one)["rows"][0].dump();
  return f;
}

/// One finished run, as a dict of plain Python objects (picklable: results travel between Dask
/// workers): engine, time, values, names, units, summary (the text of summary.json), row.
py::dict runDict(const Finished& f) {
  const TimeSeries& ts = f.result.series;
  py::dict d;
  d["engine"] = f.engine_name;
  d["time"] = vectorArray(ts.time());
  d["values"] = channelMatrix(ts);
  d["names"] = ts.channelNames();
  std::vector<std::string> units;
  for (const auto& n : ts.channelNames()) units.push_back(analysis::channelUnit(n));
  d["units"] = units;
  d["summary"] = f.summary_text;
  d["row"] = f.row_text;
  return d;
}

// ------------------------------------------------------------------ loaders
Vehicle loadVehicleWith(const std::string& path, const std::map<std::string, std::string>& overrides) {
  const std::string file = resolveVehiclePath(path);
  if (overrides.empty()) return Vehicle{std::make_shared<const VehicleParameters>(loadVehicle(file))};
  const validation::ParameterSpace space(file);
  for (const auto& kv : overrides) {
    if (validation::ParameterSpace::isScenarioKey(kv.first))
      throw Error(kv.first + ": a scenario key; give it to load_scenario's overrides");
    space.checkKey(kv.first);
  }
  return Vehicle{std::make_shared<const VehicleParameters>(space.vehicle(overrides))};
}

ScenarioHandle loadScenarioWith(const std::string& name_or_path, const Vehicle& vehicle,
                                const std::map<std::string, std::string>& overrides, std::optional<double> speed_mph,
                                std::optional<double> duration_s, const std::string& freight_location,
                                const std::string& track, std::optional<long long> track_seed) {
  const std::string file = resolveScenarioPath(name_or_path);
  Scenario s;
  if (overrides.empty()) {
    s = loadScenario(file, *vehicle.p);
  } else {
    validation::Overrides scenario_keys;
    for (const auto& [k, v] : overrides) scenario_keys["scenario." + k] = v;
    const validation::ParameterSpace space(vehicle.p->source_file);
    for (const auto& kv : scenario_keys) space.checkKey(kv.first, file);
    s = space.scenario(file, *vehicle.p, scenario_keys);
    s.source_file = file;   // not the temporary copy the overrides were applied to
  }
  applyScenarioOverrides(s, speed_mph, duration_s, freight_location, *vehicle.p);
  if (!track.empty()) s.track = trackFromArgument(track, tracksDirectory());
  if (track_seed) {
    if (*track_seed < 0) throw Error("track_seed: expected a whole number >= 0, got " + std::to_string(*track_seed));
    if (s.track.random.empty())
      throw Error("track_seed: the track of scenario '" + s.name +
                  "' has no random source (give track='class3_random' or another random track, docs/track.md)");
    for (RandomSpec& r : s.track.random) r.seed = static_cast<std::uint64_t>(*track_seed);
  }
  return ScenarioHandle{std::make_shared<const Scenario>(std::move(s))};
}

// ------------------------------------------------------------------ runs and analyses
py::dict run(const Vehicle& v, const ScenarioHandle& s, const RunOptions& o) {
  checkEngine(o.engine, "engine");
  const auto choice = integratorChoice(o);
  const auto settings = engineSettings(o);
  const auto steady = steadyState(o);
  const app::Loaded l = loaded(v, s);
  Finished f;
  {
    py::gil_scoped_release release;
    f = runCase(l, o, choice, settings, steady);
  }
  return runDict(f);
}

std::string staticEquilibrium(const Vehicle& v, const ScenarioHandle& s, const RunOptions& o) {
  checkEngine(o.engine, "engine");
  const auto settings = engineSettings(o);
  const app::Loaded l = loaded(v, s);
  py::gil_scoped_release release;
  return app::staticEquilibriumReport(staticState(makeModel(l.vehicle, l.scenario, settings), o.engine), l).dump();
}

std::string modes(const Vehicle& v, const ScenarioHandle& s, const RunOptions& o, std::optional<double> angle_length_in) {
  checkEngine(o.engine, "engine");
  checkRange("angle_length_in", angle_length_in, app::option_bounds::kAngleLength);
  const auto settings = engineSettings(o);
  const app::Loaded l = loaded(v, s);
  py::gil_scoped_release release;   // modelModes() makes the damping viscous, as `railcar modes`
  return app::modesReport(modelModes(makeModel(l.vehicle, l.scenario, settings), o.engine, angle_length_in), l).dump();
}

/// Both runs (one per thread, as `railcar compare`), then compare.json's document.
py::tuple compare(const Vehicle& v, const ScenarioHandle& s, const RunOptions& reference, const RunOptions& other) {
  checkEngine(reference.engine, "engines");
  checkEngine(other.engine, "engines");
  const auto choice = integratorChoice(reference);
  const auto settings = engineSettings(reference);
  const app::Loaded l = loaded(v, s);
  Finished a, b;
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    std::exception_ptr eb;
    std::thread t([&] {
      try {
        b = runCase(l, other, choice, settings, {});
      } catch (...) {
        eb = std::current_exception();
      }
    });
    try {
      a = runCase(l, reference, choice, settings, {});
    } catch (...) {
      t.join();
      throw;
    }
    t.join();
    if (eb) std::rethrow_exception(eb);
    if (a.engine_name == b.engine_name)
      throw Error("engines: expected REFERENCE,OTHER (two engines), got '" + reference.engine + "," + other.engine + "'");
    const analysis::Comparison c =
        analysis::compareSeries(a.result.series, b.result.series, a.engine_name, b.engine_name);
    j = analysis::comparisonJson(c);
    j["scenario"] = l.scenario.name;
    j["speed_mph"] = l.scenario.speed_mph;
    j["duration_s"] = l.scenario.duration_s;
  }
  return py::make_tuple(j.dump(), runDict(a), runDict(b));
}

/// `railcar sweep`: (sweep.json's document, sweep.csv's text).
py::tuple sweep(const Vehicle& v, const ScenarioHandle& s, const std::vector<double>& speeds, const RunOptions& o,
                int jobs, const std::string& direction) {
  checkEngine(o.engine, "engine");
  if (speeds.empty()) throw Error("speeds: expected at least one speed");
  if (speeds.size() > analysis::kMaxSweepRuns)
    throw Error("speeds: " + std::to_string(speeds.size()) + " runs; at most " +
                std::to_string(analysis::kMaxSweepRuns) + " are allowed");
  for (double x : speeds)
    if (!scenario_bounds::kSpeed.contains(x))
      throw Error("speeds: every speed must be " + scenario_bounds::kSpeed.expected() + ", got " + roundTripText(x));
  checkRange("jobs", jobs > 0 ? std::optional<double>(jobs) : std::nullopt, app::option_bounds::kJobs);
  analysis::SweepOptions so;
  so.engine = o.engine;
  so.engine_settings = engineSettings(o);
  so.jobs = jobs;
  so.direction = analysis::parseSweepDirection(direction);
  so.steady_state = steadyState(o);
  so.integrator = app::integratorOptions(integratorChoice(o), o.engine);
  const app::Loaded l = loaded(v, s);
  std::string report, csv;
  {
    py::gil_scoped_release release;
    const analysis::SweepResult r = analysis::runSweep(l.vehicle, l.scenario, speeds, so);
    report = app::sweepReport(r, l, so.integrator.relative_tolerance).dump();
    csv = analysis::sweepCsv(r);
  }
  return py::make_tuple(report, csv);
}

std::string damping(const Vehicle& v, std::optional<double> frequency_hz, std::optional<double> speed_mph,
                    std::optional<double> amplitude_in) {
  checkRange("frequency_hz", frequency_hz, app::option_bounds::kDampingFrequency);
  checkRange("speed_mph", speed_mph, scenario_bounds::kSpeed);
  checkRange("amplitude_in", amplitude_in, app::option_bounds::kDampingAmplitude);
  app::DampingOptions o;
  o.frequency_hz = frequency_hz;
  o.speed_mph = speed_mph;
  o.amplitude_in = amplitude_in;
  return app::dampingReportFor(*v.p, o).dump();
}

/// Writes DIR/timeseries.csv and DIR/summary.json of a run dict as `railcar run` does.
std::string writeRun(const std::string& dir, py::array_t<double, py::array::c_style | py::array::forcecast> time,
                     py::array_t<double, py::array::c_style | py::array::forcecast> values,
                     const std::vector<std::string>& names, const std::string& summary_json) {
  if (time.ndim() != 1 || values.ndim() != 2 || values.shape(0) != time.shape(0) ||
      values.shape(1) != static_cast<py::ssize_t>(names.size()))
    throw Error("write: time, values and names do not fit together (a run's own arrays expected)");
  TimeSeries ts(names);
  auto t = time.unchecked<1>();
  auto m = values.unchecked<2>();
  std::vector<double> row(names.size());
  for (py::ssize_t i = 0; i < time.shape(0); ++i) {
    for (std::size_t j = 0; j < names.size(); ++j) row[j] = m(i, static_cast<py::ssize_t>(j));
    ts.append(t(i), row);
  }
  return app::writeRunFolder(dir, ts, nlohmann::json::parse(summary_json), "out");   // dump(2) gives the text back
}

}  // namespace
}  // namespace railcar::python

PYBIND11_MODULE(_railcar, m) {
  using namespace railcar;
  using namespace railcar::python;
  m.doc() = "railcar's C++ library (use the railcar package, docs/python.md)";
  py::register_exception<Error>(m, "Error", PyExc_ValueError);   // InputError too (a subclass)

  py::class_<Vehicle>(m, "Vehicle")
      .def_property_readonly("source_file", [](const Vehicle& v) { return v.p->source_file; })
      .def_property_readonly("damping", [](const Vehicle& v) { return std::string(app::dampingName(v.p->damping.model)); })
      .def_property_readonly("truck_type",
                             [](const Vehicle& v) { return std::string(app::truckTypeName(v.p->damping.truck_type)); })
      .def_property_readonly("carbody", [](const Vehicle& v) { return std::string(carBodyModelName(v.p->carbody.model)); });
  py::class_<ScenarioHandle>(m, "Scenario")
      .def_property_readonly("name", [](const ScenarioHandle& s) { return s.s->name; })
      .def_property_readonly("source_file", [](const ScenarioHandle& s) { return s.s->source_file; })
      .def_property_readonly("speed_mph", [](const ScenarioHandle& s) { return s.s->speed_mph; })
      .def_property_readonly("duration_s", [](const ScenarioHandle& s) { return s.s->duration_s; })
      .def_property_readonly("output_interval_s", [](const ScenarioHandle& s) { return s.s->output_interval_s; })
      .def_property_readonly("freight_location", [](const ScenarioHandle& s) { return s.s->freight.name; })
      .def_property_readonly("track_file", [](const ScenarioHandle& s) { return s.s->track.source_file; })
      .def_property_readonly("track_seeds", [](const ScenarioHandle& s) {
        std::vector<std::uint64_t> seeds;
        for (const auto& r : s.s->track.random) seeds.push_back(r.seed);
        return seeds;
      });

  py::class_<python::RunOptions>(m, "RunOptions")
      .def(py::init<>())
      .def_readwrite("engine", &python::RunOptions::engine)
      .def_readwrite("closedform_variant", &python::RunOptions::closedform_variant)
      .def_readwrite("integrator", &python::RunOptions::integrator)
      .def_readwrite("step_s", &python::RunOptions::step_s)
      .def_readwrite("rtol", &python::RunOptions::rtol)
      .def_readwrite("settle_tolerance", &python::RunOptions::settle_tolerance)
      .def_readwrite("settle_cycles", &python::RunOptions::settle_cycles)
      .def_readwrite("max_duration_s", &python::RunOptions::max_duration_s)
      .def_readwrite("settle_channel", &python::RunOptions::settle_channel);

  m.def("engine_names", [] { return engineNames(); });
  m.def("models_directory", [] { return modelsDirectory(); });
  m.def("scenario_names", [] { return availableScenarioNames(); });
  m.def("track_names", [] { return availableTrackNames(tracksDirectory()); });
  m.def("load_vehicle", &loadVehicleWith, py::arg("path"), py::arg("overrides"));
  m.def("load_scenario", &loadScenarioWith, py::arg("name_or_path"), py::arg("vehicle"), py::arg("overrides"),
        py::arg("speed_mph"), py::arg("duration_s"), py::arg("freight_location"), py::arg("track"),
        py::arg("track_seed"));
  m.def("run", &run, py::arg("vehicle"), py::arg("scenario"), py::arg("options"));
  m.def("static_equilibrium", &staticEquilibrium, py::arg("vehicle"), py::arg("scenario"), py::arg("options"));
  m.def("modes", &modes, py::arg("vehicle"), py::arg("scenario"), py::arg("options"), py::arg("angle_length_in"));
  m.def("compare", &compare, py::arg("vehicle"), py::arg("scenario"), py::arg("reference"), py::arg("other"));
  m.def("sweep", &sweep, py::arg("vehicle"), py::arg("scenario"), py::arg("speeds"), py::arg("options"),
        py::arg("jobs"), py::arg("direction"));
  m.def("damping", &damping, py::arg("vehicle"), py::arg("frequency_hz"), py::arg("speed_mph"),
        py::arg("amplitude_in"));
  m.def("write_run", &writeRun, py::arg("dir"), py::arg("time"), py::arg("values"), py::arg("names"),
        py::arg("summary_json"));
  m.def("scalar_text", &validation::scalarText, "the number as a YAML scalar that reads back to the same double");
}
