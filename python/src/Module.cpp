// The C++ half of `import railcar` (docs/python.md): pybind11 bindings of the public library
// (include/railcar/, the CMake target railcar::railcar; nothing of the command line). The Python
// package (python/railcar/__init__.py) checks the types of what a user passes and wraps these
// functions; the runs, checks and documents are the library's, the same the CLI calls, so a
// result equals the CLI's to the last digit.
//
// Conventions: documents (summaries, reports) cross as JSON text (nlohmann's shortest round-trip
// numbers, parsed by Python's json: the same doubles); time series as NumPy arrays. Every
// railcar::Error becomes railcar.Error (a ValueError) with the library's message, its inputs
// named as this package's keywords (core/InputSpelling.h). The GIL is released while engines are
// built and run, so Python threads run cases in parallel; a run checks for Ctrl-C now and then.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "railcar/Damping.h"
#include "railcar/Options.h"
#include "railcar/Regimes.h"
#include "railcar/Reports.h"
#include "railcar/railcar.h"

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

/// The options of a run, as the Python keywords give them (checked by the library's Options.h).
struct RunOptions {
  std::string engine = "simbody";
  std::string closedform_variant = "paper";
  std::string integrator = "dopri5";
  std::optional<double> step_s;
  std::optional<double> rtol;
  bool event_location = true;        // --event-location / --no-event-location
  bool locate_stick_slip = false;    // --locate-stick-slip
  std::optional<double> settle_tolerance;
  int settle_cycles = 5;
  double max_duration_s = 120.0;
  std::string settle_channel = "carbody_roll_deg";
};

/// The registry's check of an engine name, its message under the keyword `key` ("engine", "engines").
void checkEngine(const std::string& engine, const std::string& key) {
  try {
    registeredEngine(engine);
  } catch (const ArgumentError& e) {
    throw ArgumentError(key, e.message());
  }
}

/// The library's input ARGUMENT (VALUE) as a keyword of this package: "speed_mph", "engine='simbody'".
std::string keywordSpelling(const std::string& argument, const std::string& value) {
  return value.empty() ? argument : argument + "='" + value + "'";
}

void checkRange(const std::string& key, std::optional<double> v, const NumberRange& range) {
  if (v) checkArgument(key, *v, range);
}

/// The library's run options of the keywords (checked: ranges, names, the steady state).
railcar::RunOptions libraryOptions(const RunOptions& o) {
  checkEngine(o.engine, "engine");
  checkRange("step_s", o.step_s, option_bounds::kStep);
  checkRange("rtol", o.rtol, option_bounds::kRtol);
  railcar::RunOptions r;
  r.engine = o.engine;
  r.integrator = parseIntegrator(o.integrator);
  if (o.step_s) r.rk4_step_s = *o.step_s;
  r.relative_tolerance = o.rtol;
  r.locate_events = o.event_location;
  r.locate_stick_slip = o.locate_stick_slip;
  r.steady_state = steadyStateOptionsFor(o.settle_tolerance, o.settle_cycles, o.max_duration_s, o.settle_channel);
  return r;
}

/// The model of the handles (shared, not copied) with the keywords' engine settings.
Model modelOf(const Vehicle& v, const ScenarioHandle& s, const RunOptions& o) {
  return Model{v.p, s.s, engineSettingsFor(o.closedform_variant)};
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

// ------------------------------------------------------------------ Ctrl-C during a run
/// Ends a run whose Python signal handler raised (KeyboardInterrupt for Ctrl-C); the exception
/// stays pending in the calling thread's Python state and is raised once the GIL is back.
struct PythonSignalRaised : Error {
  PythonSignalRaised() : Error("interrupted by a Python signal handler") {}
};

/// Wall time between two checks for signals during a run (<= 0: no checks); _set_interrupt_check_s.
double g_interrupt_check_s = 0.1;
/// Runs ended by a signal (for the tests: the run stopped, not merely finished before the handler ran).
std::atomic<long> g_runs_interrupted{0};

/// The progress hook of a run called from Python: at most every g_interrupt_check_s of wall time
/// (the hook itself comes every 20 output samples; a clock read otherwise) it takes the GIL and
/// runs Python's signal handlers (PyErr_CheckSignals, which does nothing outside the main
/// thread); if one raised, the run ends with PythonSignalRaised, its engine and partial result
/// discarded, nothing written.
ProgressCallback interruptCheck() {
  if (!(g_interrupt_check_s > 0.0)) return {};
  const auto interval = std::chrono::duration<double>(g_interrupt_check_s);
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [last, interval](double, double) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < interval) return;
    *last = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw PythonSignalRaised();
  };
}

/// Builds the engine and runs it, as `railcar run` does, and makes its documents; call without the GIL.
Finished runCase(const Model& m, const railcar::RunOptions& o, const ProgressCallback& progress = {}) {
  Finished f;
  auto engine = makeEngineFor(m, o.engine);
  const IntegratorOptions io = integratorOptionsFor(o, m.vehicle->damping.model);
  RunControl control = runControlFor(*m.scenario, *m.vehicle);
  control.steady_state = o.steady_state;
  f.result = simulate(*engine, *m.scenario, io, progress, control);
  f.engine_name = engine->name();
  const nlohmann::json summary = summarizeRun(f.result);   // once: it refines extrema and filters
  f.summary_text = runSummaryDocument(*m.vehicle, *m.scenario, *engine, io, f.result, summary).dump(2) + "\n";
  analysis::SweepResult one;
  one.rows.push_back(analysis::sweepRowOf(m.scenario->speed_mph, f.result, summary));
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
  return Vehicle{std::make_shared<const VehicleParameters>(loadVehicleFile(path, overrides))};
}

ScenarioHandle loadScenarioWith(const std::string& name_or_path, const Vehicle& vehicle,
                                const std::map<std::string, std::string>& overrides, std::optional<double> speed_mph,
                                std::optional<double> duration_s, const std::string& freight_location,
                                const std::string& track, std::optional<long long> track_seed) {
  Scenario s = loadScenarioFile(name_or_path, *vehicle.p, overrides);
  applyScenarioChanges(s, {speed_mph, duration_s, freight_location, track, track_seed}, *vehicle.p);
  return ScenarioHandle{std::make_shared<const Scenario>(std::move(s))};
}

// ------------------------------------------------------------------ runs and analyses
py::dict run(const Vehicle& v, const ScenarioHandle& s, const RunOptions& o) {
  const railcar::RunOptions ro = libraryOptions(o);
  const Model m = modelOf(v, s, o);
  Finished f;
  try {
    py::gil_scoped_release release;
    f = runCase(m, ro, interruptCheck());
  } catch (const PythonSignalRaised&) {
    ++g_runs_interrupted;
    throw py::error_already_set();   // the pending KeyboardInterrupt (or the handler's exception)
  }
  return runDict(f);
}

std::string staticEquilibrium(const Vehicle& v, const ScenarioHandle& s, const RunOptions& o) {
  checkEngine(o.engine, "engine");
  const Model m = modelOf(v, s, o);
  py::gil_scoped_release release;
  return staticEquilibriumReport(staticState(m, o.engine), *m.vehicle, *m.scenario).dump();
}

std::string modes(const Vehicle& v, const ScenarioHandle& s, const RunOptions& o, std::optional<double> angle_length_in) {
  checkEngine(o.engine, "engine");
  checkRange("angle_length_in", angle_length_in, option_bounds::kAngleLength);
  const Model m = modelOf(v, s, o);
  py::gil_scoped_release release;   // modelModes() makes the damping viscous, as `railcar modes`
  return modesReport(modelModes(m, o.engine, angle_length_in), *m.vehicle, *m.scenario).dump();
}

/// Both runs (one per thread, as `railcar compare`), then compare.json's document.
py::tuple compare(const Vehicle& v, const ScenarioHandle& s, const RunOptions& reference, const RunOptions& other) {
  checkEngine(reference.engine, "engines");
  checkEngine(other.engine, "engines");
  railcar::RunOptions ra = libraryOptions(reference), rb = libraryOptions(other);
  ra.steady_state = rb.steady_state = {};   // compare runs the scenario's duration
  const Model m = modelOf(v, s, reference);
  Finished a, b;
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    std::exception_ptr eb;
    std::thread t([&] {
      try {
        b = runCase(m, rb);
      } catch (...) {
        eb = std::current_exception();
      }
    });
    try {
      a = runCase(m, ra);
    } catch (...) {
      t.join();
      throw;
    }
    t.join();
    if (eb) std::rethrow_exception(eb);
    if (a.engine_name == b.engine_name)
      throw ArgumentError("engines", "expected REFERENCE,OTHER (two engines), got '" + reference.engine + "," +
                                         other.engine + "'");
    const analysis::Comparison c =
        analysis::compareSeries(a.result.series, b.result.series, a.engine_name, b.engine_name);
    j = analysis::comparisonJson(c);
    j["scenario"] = m.scenario->name;
    j["speed_mph"] = m.scenario->speed_mph;
    j["duration_s"] = m.scenario->duration_s;
  }
  return py::make_tuple(j.dump(), runDict(a), runDict(b));
}

/// `railcar sweep`: (sweep.json's document, sweep.csv's text).
py::tuple sweep(const Vehicle& v, const ScenarioHandle& s, const std::vector<double>& speeds, const RunOptions& o,
                int jobs, const std::string& direction) {
  const railcar::RunOptions ro = libraryOptions(o);
  if (speeds.empty()) throw ArgumentError("speeds", "expected at least one speed");
  if (speeds.size() > analysis::kMaxSweepRuns)
    throw ArgumentError("speeds", std::to_string(speeds.size()) + " runs; at most " +
                                      std::to_string(analysis::kMaxSweepRuns) + " are allowed");
  for (double x : speeds)
    if (!scenario_bounds::kSpeed.contains(x))
      throw ArgumentError("speeds", "every speed must be " + scenario_bounds::kSpeed.expected() + ", got " +
                                        roundTripText(x));
  checkRange("jobs", jobs > 0 ? std::optional<double>(jobs) : std::nullopt, option_bounds::kJobs);
  const Model m = modelOf(v, s, o);
  analysis::SweepOptions so;
  so.engine = o.engine;
  so.jobs = jobs;
  so.direction = analysis::parseSweepDirection(direction);
  so.steady_state = ro.steady_state;
  so.integrator = integratorOptionsFor(ro, m.vehicle->damping.model);
  std::string report, csv;
  {
    py::gil_scoped_release release;
    const analysis::SweepResult r = sweepSpeeds(m, speeds, so);
    report = sweepReport(r, *m.vehicle, *m.scenario, so.integrator).dump();
    csv = analysis::sweepCsv(r);
  }
  return py::make_tuple(report, csv);
}

std::string damping(const Vehicle& v, std::optional<double> frequency_hz, std::optional<double> speed_mph,
                    std::optional<double> amplitude_in) {
  checkRange("frequency_hz", frequency_hz, option_bounds::kDampingFrequency);
  checkRange("speed_mph", speed_mph, scenario_bounds::kSpeed);
  checkRange("amplitude_in", amplitude_in, option_bounds::kDampingAmplitude);
  return dampingStudy(*v.p, {frequency_hz, speed_mph, amplitude_in}).dump();
}

/// `railcar regimes`: results.json's document of the suite on the vehicle (local threads).
/// With `verify_with` (an engine name; "" for none), the `verify_cases` governing cases rerun on it
/// (results.json "verification", railcar::verifyRegimes).
std::string regimes(const std::string& suite_name_or_path, const Vehicle& v, const RunOptions& o, int jobs,
                    const std::string& verify_with, int verify_cases) {
  const railcar::RunOptions ro = libraryOptions(o);
  checkRange("jobs", jobs > 0 ? std::optional<double>(jobs) : std::nullopt, option_bounds::kJobs);
  railcar::RunOptions reference = ro;
  if (!verify_with.empty()) {
    checkEngine(verify_with, "verify_with");
    checkRange("verify_cases", verify_cases, option_bounds::kVerifyCases);
    reference.engine = verify_with;
  }
  const studies::Suite suite = studies::loadSuite(resolveSuitePath(suite_name_or_path));
  const EngineSettings settings = engineSettingsFor(o.closedform_variant);
  py::gil_scoped_release release;
  studies::StudyResult r = runRegimes(suite, *v.p, ro, settings, jobs);
  if (!verify_with.empty()) r.verification = verifyRegimes(suite, *v.p, r, reference, settings, verify_cases, jobs);
  return studies::studyJson(r, suite).dump();
}

/// The suite file and its plan's cases as (regime, speed_mph), in case order (railcar.regime_cases).
py::tuple regimeCases(const std::string& suite_name_or_path, const Vehicle& v, const RunOptions& o) {
  const railcar::RunOptions ro = libraryOptions(o);
  const std::string path = resolveSuitePath(suite_name_or_path);
  const studies::Suite suite = studies::loadSuite(path);
  const EngineSettings settings = engineSettingsFor(o.closedform_variant);
  std::vector<std::pair<std::string, double>> cases;
  {
    py::gil_scoped_release release;
    const studies::StudyPlan plan = planRegimes(suite, *v.p, ro, settings);
    for (const studies::StudyCase& c : plan.cases) cases.emplace_back(suite.regimes[c.regime].name, c.scenario.speed_mph);
  }
  return py::make_tuple(path, cases);
}

/// Runs case `index` of the suite's plan where it lands (a thread, a Dask worker): its outcome's
/// text (studies::caseOutcomeJson).
std::string regimeCase(const std::string& suite_file, const Vehicle& v, const RunOptions& o, std::size_t index,
                       bool keep_history) {
  const railcar::RunOptions ro = libraryOptions(o);
  const studies::Suite suite = studies::loadSuite(suite_file);
  const EngineSettings settings = engineSettingsFor(o.closedform_variant);
  py::gil_scoped_release release;
  const studies::StudyPlan plan = planRegimes(suite, *v.p, ro, settings);
  return studies::caseOutcomeJson(runRegimeCase(plan, index, suite, *v.p, ro, settings, keep_history));
}

/// results.json's document of the cases' outcomes (in case order); with `out`, also the folder
/// `railcar regimes --out` writes (without figures).
std::string assembleRegimesOf(const std::string& suite_file, const Vehicle& v, const RunOptions& o,
                              const std::vector<std::string>& outcomes, int jobs, double wall_time_s,
                              const std::string& out) {
  const railcar::RunOptions ro = libraryOptions(o);
  const studies::Suite suite = studies::loadSuite(suite_file);
  const EngineSettings settings = engineSettingsFor(o.closedform_variant);
  py::gil_scoped_release release;
  std::vector<studies::CaseOutcome> xs;
  for (const std::string& text : outcomes) xs.push_back(studies::caseOutcomeFromJson(text));
  const studies::StudyResult r = assembleRegimes(planRegimes(suite, *v.p, ro, settings), std::move(xs), jobs, wall_time_s);
  if (!out.empty())
    writeRegimesFolder(out, r, suite, [](const std::string&) {
      return std::string("figures are drawn by `railcar regimes` only (not by railcar.study)");
    });
  return studies::studyJson(r, suite).dump();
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
  return writeRunFolder(dir, ts, nlohmann::json::parse(summary_json));   // dump(2) gives the text back
}

}  // namespace
}  // namespace railcar::python

PYBIND11_MODULE(_railcar, m) {
  using namespace railcar;
  using namespace railcar::python;
  m.doc() = "railcar's C++ library (use the railcar package, docs/python.md)";
  static py::exception<Error> error_type(m, "Error", PyExc_ValueError);
  // every railcar::Error (InputError too) is railcar.Error with the message; an ArgumentError's
  // names its input by this package's keyword ("engine: unknown engine ...", core/InputSpelling.h)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      error_type(userMessage(e).c_str());
    }
  });
  setInputSpelling(&keywordSpelling);

  py::class_<Vehicle>(m, "Vehicle")
      .def_property_readonly("source_file", [](const Vehicle& v) { return v.p->source_file; })
      .def_property_readonly("damping", [](const Vehicle& v) { return std::string(dampingName(v.p->damping.model)); })
      .def_property_readonly("truck_type",
                             [](const Vehicle& v) { return std::string(truckTypeName(v.p->damping.truck_type)); })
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
      .def_readwrite("event_location", &python::RunOptions::event_location)
      .def_readwrite("locate_stick_slip", &python::RunOptions::locate_stick_slip)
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
  m.def("regimes", &regimes, py::arg("suite"), py::arg("vehicle"), py::arg("options"), py::arg("jobs"),
        py::arg("verify_with") = "", py::arg("verify_cases") = 3);
  m.def("regime_cases", &regimeCases, py::arg("suite"), py::arg("vehicle"), py::arg("options"));
  m.def("regime_case", &regimeCase, py::arg("suite_file"), py::arg("vehicle"), py::arg("options"), py::arg("index"),
        py::arg("keep_history"));
  m.def("assemble_regimes", &assembleRegimesOf, py::arg("suite_file"), py::arg("vehicle"), py::arg("options"),
        py::arg("outcomes"), py::arg("jobs"), py::arg("wall_time_s"), py::arg("out"));
  m.def("check_regimes_folder", &checkRegimesFolder, py::arg("out"));
  m.def("write_run", &writeRun, py::arg("dir"), py::arg("time"), py::arg("values"), py::arg("names"),
        py::arg("summary_json"));
  m.def("summary_keys", [] {
    std::vector<std::tuple<std::string, std::string, std::string>> keys;
    for (const SummaryKeyInfo& k : summaryKeyTable()) keys.emplace_back(k.name, k.unit, k.meaning);
    return keys;
  });
  m.def("_set_interrupt_check_s", [](double s) { g_interrupt_check_s = s; },
        "wall time between a run's checks for Ctrl-C (<= 0: none); for measurements");
  m.def("_runs_interrupted", [] { return g_runs_interrupted.load(); });
  m.def("scalar_text", &overrideText, "the number as a YAML scalar that reads back to the same double");
}
