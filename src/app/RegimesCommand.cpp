#include "app/RegimesCommand.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "railcar/OptionBounds.h"
#include "app/Plotting.h"
#include "output/ResultFolder.h"
#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "output/CsvWriter.h"
#include "scenario/ScenarioLoader.h"
#include "studies/RegimeReport.h"
#include "railcar/Regimes.h"
#include "studies/RegimeStudy.h"

namespace railcar::app {

namespace fs = std::filesystem;

namespace {

constexpr int kExitPass = 0, kExitFail = 1, kExitError = 2, kExitVerdictFlips = 3;

std::vector<std::string> regimesCompareEntries() { return {"compare.json", "compare.md", "figures"}; }

nlohmann::json readResults(const std::string& dir) {
  const std::string path = fs::is_directory(dir) ? dir + "/results.json" : dir;
  std::ifstream in(path);
  if (!in) throw Error("--compare: cannot read " + path + " (a folder written by `railcar regimes --out`)");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw Error("--compare: " + path + " is not valid JSON: " + e.what());
  }
}

/// Draws DIR/figures with `plot.py KIND DIR` unless disabled; "" when drawn, else why not.
std::string drawFigures(const std::string& kind, const std::string& dir, const RegimesOptions& o) {
  if (o.no_plots) return "--no-plots was given";
  std::ostringstream diag;
  const PlotStatus st = plotDirectory(kind, dir, diag, o.json || o.quiet);
  if (st == PlotStatus::Plotted) return "";
  std::string note = diag.str();
  while (!note.empty() && note.back() == '\n') note.pop_back();
  std::cerr << note << "\n";
  return note.empty() ? "the plotting tool failed" : note;
}

int compareCommand(const RegimesOptions& o) {
  const nlohmann::json a = readResults(o.compare[0]), b = readResults(o.compare[1]);
  const studies::Suite suite = studies::loadSuite(resolveSuitePath(o.suite));
  if (a.at("suite") != suite.name || b.at("suite") != suite.name)
    throw Error("--compare: the results are not of suite '" + suite.name + "' (" + suite.source_file + ")");
  const std::string la = fs::path(o.compare[0]).filename().string(), lb = fs::path(o.compare[1]).filename().string();
  nlohmann::json c = studies::compareResults(a, b, la.empty() ? "A" : la, lb.empty() || lb == la ? "B" : lb);
  ResultFolder folder(o.out.empty() ? defaultOutputFolder("regimes-compare-", suite.name) : o.out,
                      regimesCompareEntries());
  writeTextFileAtomically(folder.file("compare.json"), c.dump(2) + "\n");
  // plot.py reads both results from the paths in compare.json
  c["results"] = {fs::absolute(o.compare[0]).string(), fs::absolute(o.compare[1]).string()};
  writeTextFileAtomically(folder.file("compare.json"), c.dump(2) + "\n");
  fs::create_directories(folder.file("figures"));
  const std::string note = drawFigures("regimes-compare", folder.file(""), o);
  writeTextFileAtomically(folder.file("compare.md"), studies::compareMarkdown(c, note));
  folder.commit();
  if (o.json) std::cout << c.dump(2) << "\n";
  else std::cout << studies::compareMarkdown(c, note) << "\nwrote " << folder.destination() << "/compare.md\n";
  return kExitPass;
}

/// The verification's lines on the terminal: one per rerun case, a flipped verdict named.
std::string verificationText(const studies::RegimeVerification& v, const std::string& engine) {
  std::ostringstream out;
  out << "verified with " << v.engine << " (the " << v.cases.size() << " cases of smallest margin):"
      << (v.cases.empty() ? " no judged case\n" : "\n");
  for (const studies::VerifiedRegimeCase& c : v.cases) {
    char line[320];
    std::snprintf(line, sizeof line, "  %s at %g mph: %s = %.6g (%s) / %.6g (%s), rel. diff %.2e; %s / %s%s\n",
                  c.regime.c_str(), c.speed_mph, c.governing.key.c_str(), c.governing.value, engine.c_str(),
                  c.governing.reference, v.engine.c_str(), c.governing.rel_diff, c.pass ? "pass" : "FAIL",
                  c.reference_pass ? "pass" : "FAIL", c.agrees() ? "" : "  <- VERDICT FLIPS");
    out << line;
  }
  if (v.verdict_flips > 0)
    out << v.verdict_flips << " verdict" << (v.verdict_flips == 1 ? "" : "s")
        << " differ between the engines: the study's verdict depends on the engine (exit status 3)\n";
  return out.str();
}

int studyCommand(const RegimesOptions& o) {
  const studies::Suite suite = studies::loadSuite(resolveSuitePath(o.suite));
  const VehicleParameters vehicle = loadVehicleOptions(o.model);
  RunOptions ro;
  ro.engine = o.model.engine;
  ro.relative_tolerance = o.rtol;
  checkRegimesFolder(o.out);   // before the runs: a folder of other files is refused
  ProgressBar bar(o.quiet || o.json);
  const auto start = std::chrono::steady_clock::now();
  studies::StudyResult r = runRegimes(suite, vehicle, ro, engineSettings(o.model), o.jobs, [&](std::size_t done, std::size_t total) {
    if (!bar.enabled()) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left = elapsed / static_cast<double>(done) * static_cast<double>(total - done);
    char suffix[96];
    std::snprintf(suffix, sizeof suffix, "%zu/%zu cases, %.0f s left   ", done, total, left);
    bar.draw(static_cast<double>(done) / static_cast<double>(total), suffix);
  });
  if (!o.verify.engine.empty()) {   // the governing cases again on the reference engine, at its own tolerance
    RunOptions rv = ro;
    rv.engine = o.verify.engine;
    if (!o.quiet && !o.json)
      std::cerr << "verifying the " << o.verify.cases << " governing cases on " << o.verify.engine << "\n";
    r.verification = verifyRegimes(suite, vehicle, r, rv, engineSettings(o.model), o.verify.cases, o.jobs);
  }
  const nlohmann::json j = studies::studyJson(r, suite);
  const std::string destination =
      writeRegimesFolder(o.out, r, suite, [&](const std::string& dir) { return drawFigures("regimes", dir, o); });
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "suite " << r.suite << ": " << (r.pass ? "PASS" : "FAIL") << " (" << r.cases << " cases, "
              << r.wall_time_s << " s on " << r.jobs << " threads)\n";
    for (const nlohmann::json& g : j.at("regimes")) {
      std::cout << "  " << g.at("name").get<std::string>() << ": " << g.at("verdict").get<std::string>();
      if (!g.at("governing").is_null())
        std::cout << ", governing " << g.at("governing").at("criterion").get<std::string>() << " = "
                  << g.at("governing").at("value").get<double>()
                  << (g.at("governing").at("unit") == "1" ? "" : " " + g.at("governing").at("unit").get<std::string>())
                  << " (limit " << g.at("governing").at("limit").get<double>() << ") at "
                  << g.at("worst_speed_mph").get<double>() << " mph";
      std::cout << "\n";
    }
    for (const studies::NotModeled& n : r.not_modeled) std::cout << "  " << n.regime << ": not modeled\n";
    if (r.verification) std::cout << verificationText(*r.verification, r.engine);
    std::cout << "wrote " << destination << "/report.md\n";
  }
  if (r.verification && r.verification->verdict_flips > 0) return kExitVerdictFlips;
  return r.pass ? kExitPass : kExitFail;
}

}  // namespace

CLI::App* addRegimesCommand(CLI::App& app, RegimesOptions& o) {
  auto* cmd = app.add_subcommand(
      "regimes",
      "service-worthiness study: every regime x speed of a suite judged against its criteria; DIR/results.json, "
      "DIR/report.md (docs/regimes.md). Exit 0: all pass, 1: a criterion fails, 2: error, 3: with --verify-with, a "
      "verified case's verdict differs on the reference engine");
  cmd->add_option("--suite", o.suite, "suite file or a name in models/suites (tangent-track)")->required();
  addModelOptions(cmd, o.model, ModelOptionSet{false, false, true, false});
  cmd->add_option("--rtol", o.rtol, "dopri5 relative tolerance (absolute = rtol/100); default: " + defaultToleranceList() + " (docs/performance.md)")
      ->check(checkedNumber(option_bounds::kRtol));
  cmd->add_option("--jobs", o.jobs, "worker threads (default: all cores); results do not depend on it")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--out", o.out, "result folder (required for a study; --compare: default out/regimes-compare-SUITE)");
  cmd->add_option("--compare", o.compare, "DIR_A DIR_B: two result folders of this suite side by side")
      ->expected(2);
  addVerifyOptions(cmd, o.verify, "the study's governing cases (the judged cases of smallest normalized margin)",
                   "results.json \"verification\" and report.md (each case's governing criterion on both engines and "
                   "both verdicts; exit status 3 if a verdict differs)");
  cmd->add_flag("--json", o.json, "print results.json (or compare.json) on stdout");
  cmd->add_flag("--quiet", o.quiet, "no progress bar");
  cmd->add_flag("--no-plots", o.no_plots, "do not draw figures (report.md without them)");
  return cmd;
}

int runRegimesCommand(const RegimesOptions& o) {
  try {
    if (!o.compare.empty()) return compareCommand(o);
    if (o.out.empty()) throw Error("regimes: --out DIR is required (the result folder)");
    return studyCommand(o);
  } catch (const std::exception& e) {
    std::cerr << "railcar: error: " << userMessage(e) << "\n";
    return kExitError;
  }
}

}  // namespace railcar::app
