#pragma once
// The validation suite (`railcar validate`): the paper's published results as
// data (models/validation/*.yaml, schema railcar-validation-1), run on an engine,
// each quantity given a verdict against a band justified in the case file and
// in docs/validation.md.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/VehicleParameters.h"
#include "sim/Simulation.h"

namespace railcar::validation {

enum class BandKind { Relative, Absolute };
enum class Expectation { Pass, Fail };

/// How a quantity is measured on a run (the `metric` key):
///   summary:/json/pointer          a number of summary.json (docs/outputs.md)
///   summary_max:/json/pointer      the largest element of a list in summary.json
///   sweep:critical_speed_mph       the speed of maximum roll p-p of the case's sweep
///   spectrum:CHANNEL:dominant_frequency_hz | spectrum:CHANNEL:dominant_amplitude
///                                  of the channel's amplitude spectrum after spectrum_start_s
struct Quantity {
  std::string name;
  std::string metric;
  double paper = 0.0;          // the paper's value
  std::string paper_source;    // where the paper gives it (table row, section, figure)
  BandKind band_kind = BandKind::Relative;
  double band = 0.0;           // allowed |railcar - paper|: absolute, or relative to |paper|
  Expectation expected = Expectation::Pass;
  std::string reason;          // why this band, and why this expectation
};

struct Case {
  std::string name;
  std::string title;
  std::string source_file;
  std::string scenario;                      // name or file, as for --scenario
  std::optional<double> speed_mph;           // nullopt: "critical", found by the sweep
  std::string critical_speed_search_mph;     // LO:HI:STEP, or "none"
  double duration_s = 0.0;
  std::string freight_location;              // cg | roof | front_floor
  double spectrum_start_s = 0.0;             // spectra use t >= this (steady state)
  bool report_figures = false;               // draw its figures into the report
  std::vector<Quantity> quantities;
};

/// Loads every *.yaml of `directory` (sorted by name), validated like the other
/// input files (railcar::InputError naming the file and the key).
std::vector<Case> loadCases(const std::string& directory);
Case loadCase(const std::string& path);

struct QuantityResult {
  std::string case_name;
  Quantity quantity;
  std::optional<double> value;   // nullopt: the run never produced it (e.g. no wheel lift)
  double speed_mph = 0.0;        // the speed the case ran at
  bool within_band = false;
  bool as_expected() const { return within_band == (quantity.expected == Expectation::Pass); }
};

struct Report {
  std::string engine;
  std::vector<QuantityResult> results;
  /// Quantities expected to pass that did not: `railcar validate` exits non-zero if any.
  int unexpected_failures() const;
};

using Progress = std::function<void(const std::string& what)>;

/// Runs every case on `engine` (sweeps in parallel on `jobs` threads). With a non-empty
/// `artifacts` directory, each case's run is also written to ARTIFACTS/CASE-ENGINE/
/// (timeseries.csv, summary.json, and sweep.json when the case runs a sweep).
Report run(const std::vector<Case>& cases, const VehicleParameters& vehicle, const std::string& engine,
           const IntegratorOptions& integrator, int jobs, const Progress& progress = {},
           const std::string& artifacts = "", const EngineSettings& settings = {});

nlohmann::json reportJson(const Report& report);
std::string formatReportTable(const Report& report);
/// The whole of docs/validation.md for one or more engines: method, bands, results (one
/// table per case, one column per engine), and the figures listed in `figures` (paths
/// relative to the report, with a caption each).
std::string reportMarkdown(const std::vector<Report>& reports, const std::vector<Case>& cases,
                           const std::vector<std::pair<std::string, std::string>>& figures = {});

}  // namespace railcar::validation
