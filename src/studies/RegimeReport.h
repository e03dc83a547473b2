#pragma once
// report.md of `railcar regimes` and the side-by-side comparison of two results (docs/regimes.md
// "report.md", "Comparing designs"), written from results.json so that a comparison needs only
// the two result folders.
#include <string>

#include <nlohmann/json.hpp>

namespace railcar::studies {

/// The figures of a regime that tools/plot.py regimes draws (names inside DIR/figures).
std::string criteriaFigureName(const std::string& regime);
std::string worstCaseFigureName(const std::string& regime);
std::string compareFigureName(const std::string& regime);

/// report.md: the summary table a reviewer reads first (regime, governing criterion, worst
/// value, limit, margin, verdict), the regimes not modeled with their reasons, then per regime
/// its figures and a table of every criterion at every speed. `figures_note`: empty when the
/// figures were drawn, else why not (the figure links are left out).
std::string regimesReportMarkdown(const nlohmann::json& results, const std::string& figures_note);

/// Two results of the same suite side by side: per regime and criterion, each design's worst
/// value (over the speeds), its speed, the limit and the verdicts. Throws railcar::ArgumentError
/// (argument "compare") when the suites differ or a regime is missing from one of them.
nlohmann::json compareResults(const nlohmann::json& a, const nlohmann::json& b, const std::string& label_a,
                              const std::string& label_b);
std::string compareMarkdown(const nlohmann::json& comparison, const std::string& figures_note);

}  // namespace railcar::studies
