#include "studies/RegimeReport.h"

#include <cmath>
#include <sstream>

#include "core/Error.h"

namespace railcar::studies {

using nlohmann::json;

namespace {

std::string num(const json& v, int digits = 4) {
  if (v.is_null()) return "-";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_string()) return v.get<std::string>();
  std::ostringstream s;
  s.precision(digits);
  s << v.get<double>();
  return s.str();
}

/// " UNIT", or "" for a ratio (unit "1").
std::string unitSuffix(const json& unit) { return unit == "1" ? "" : " " + unit.get<std::string>(); }

std::string verdictText(const json& pass) { return pass.is_null() ? "reported" : pass.get<bool>() ? "pass" : "**FAIL**"; }

/// The worst value of criterion `id` over a regime's speeds: (case index, or -1).
int worstSpeedOf(const json& regime, const std::string& id, bool lower) {
  int best = -1;
  double bv = 0.0;
  for (std::size_t i = 0; i < regime.at("speeds").size(); ++i) {
    const json& c = regime.at("speeds")[i].at("criteria").at(id);
    const double v = c.at("value").get<double>();
    if (best < 0 || (lower ? v < bv : v > bv)) {
      best = static_cast<int>(i);
      bv = v;
    }
  }
  return best;
}

/// "## Verification by ENGINE": the governing cases rerun on the reference engine (results.json
/// "verification"), a flipped verdict in bold.
void verificationSection(std::ostringstream& o, const json& r) {
  const json& v = r.at("verification");
  const std::string eng = r.at("engine").get<std::string>(), ref = v.at("engine").get<std::string>();
  o << "## Verification by " << ref << "\n\n";
  const int flips = v.at("verdict_flips").get<int>();
  o << "The " << v.at("cases").size() << " judged cases of smallest normalized margin were run again on " << ref
    << " and judged by the same criteria (docs/regimes.md \"Verification by a reference engine\"). ";
  if (v.at("cases").empty()) o << "The study has no judged case.\n\n";
  else if (flips == 0)
    o << "**Every verdict agrees**; the largest relative difference of a governing criterion is "
      << num(v.at("max_rel_diff"), 3) << " (" << num(v.at("worst_metric")) << ", " << num(v.at("worst_regime")) << " at "
      << num(v.at("worst_speed_mph")) << " mph).\n\n";
  else
    o << "**" << flips << " verdict" << (flips == 1 ? " differs" : "s differ") << " between " << eng << " and " << ref
      << ": the study's verdict depends on the engine** (exit status 3).\n\n";
  if (v.at("cases").empty()) return;
  o << "| regime | speed, mph | governing criterion | " << eng << " | " << ref << " | relative difference | verdict, "
    << eng << " | verdict, " << ref << " | agrees |\n|---|---|---|---|---|---|---|---|---|\n";
  auto verdict = [](const json& pass) { return pass.get<bool>() ? std::string("pass") : std::string("**FAIL**"); };
  for (const json& c : v.at("cases"))
    o << "| " << c.at("regime").get<std::string>() << " | " << num(c.at("speed_mph")) << " | "
      << c.at("criterion").get<std::string>() << " | " << num(c.at("value"), 6) << unitSuffix(c.at("unit")) << " | "
      << num(c.at("reference"), 6) << unitSuffix(c.at("unit")) << " | " << num(c.at("rel_diff"), 3) << " | "
      << verdict(c.at("pass")) << " | " << verdict(c.at("reference_pass")) << " | "
      << (c.at("agrees").get<bool>() ? "yes" : "**NO: the verdict flips**") << " |\n";
  o << "\n";
}

}  // namespace

std::string criteriaFigureName(const std::string& regime) { return regime + "_criteria.png"; }
std::string worstCaseFigureName(const std::string& regime) { return regime + "_worst_case.png"; }
std::string compareFigureName(const std::string& regime) { return "compare_" + regime + ".png"; }

std::string regimesReportMarkdown(const json& r, const std::string& figures_note) {
  std::ostringstream o;
  o << "# Service-worthiness report: suite " << r.at("suite").get<std::string>() << "\n\n";
  o << "**Verdict: " << (r.at("verdict") == "pass" ? "PASS" : "FAIL") << "** (every judged criterion of every "
    << "modeled regime at every speed). Criteria: `" << r.at("criteria_file").get<std::string>() << "`: *"
    << r.at("notice").get<std::string>() << "*.\n\n";
  if (r.contains("verification") && r.at("verification").at("verdict_flips").get<int>() > 0)
    o << "**The verdict is not confirmed by " << r.at("verification").at("engine").get<std::string>() << ": "
      << r.at("verification").at("verdict_flips").get<int>()
      << " of the governing cases change verdict on it (section \"Verification by "
      << r.at("verification").at("engine").get<std::string>() << "\").**\n\n";
  o << "Vehicle `" << r.at("vehicle").get<std::string>() << "`, engine " << r.at("engine").get<std::string>()
    << ", damping " << r.at("damping").get<std::string>() << ", " << r.at("truck_type").get<std::string>()
    << " trucks; " << r.at("cases").get<int>() << " cases. Criteria are evaluated on the integrator's dense samples "
    << "(docs/regimes.md).\n\n";
  o << "## Summary\n\n| regime | governing criterion | worst speed, mph | worst value | limit | margin | verdict |\n"
    << "|---|---|---|---|---|---|---|\n";
  for (const json& g : r.at("regimes")) {
    const json& gov = g.at("governing");
    o << "| " << g.at("name").get<std::string>() << " | ";
    if (gov.is_null()) {
      o << "(none judged) | " << num(g.at("worst_speed_mph")) << " | - | - | - | reported |\n";
      continue;
    }
    o << gov.at("criterion").get<std::string>() << " (" << gov.at("component").get<std::string>() << ") | "
      << num(g.at("worst_speed_mph")) << " | " << num(gov.at("value"))
      << unitSuffix(gov.at("unit"))
      << " | " << num(gov.at("limit")) << " | " << num(gov.at("margin")) << " | "
      << (g.at("verdict") == "pass" ? "pass" : "**FAIL**") << " |\n";
  }
  for (const json& n : r.at("not_modeled"))
    o << "| " << n.at("regime").get<std::string>() << " | not modeled | | | | | not modeled |\n";
  o << "\nThe worst speed is the one with the smallest margin as a fraction of its limit; the governing criterion "
    << "is the criterion with that margin.\n\n";
  if (r.contains("verification")) verificationSection(o, r);
  if (!r.at("not_modeled").empty()) {
    o << "## Regimes not modeled\n\n";
    for (const json& n : r.at("not_modeled"))
      o << "* **" << n.at("regime").get<std::string>() << "**: " << n.at("reason").get<std::string>() << "\n";
    o << "\n";
  }
  o << "## Criteria\n\n| criterion | quantity | evaluation | window, s | limit | source |\n|---|---|---|---|---|---|\n";
  for (auto it = r.at("criteria").begin(); it != r.at("criteria").end(); ++it) {
    const json& c = it.value();
    o << "| " << it.key() << " | " << c.at("quantity").get<std::string>() << " | " << c.at("evaluation").get<std::string>()
      << " | " << (c.contains("window_s") ? num(c.at("window_s")) : "-") << " | "
      << (c.at("limit").is_null() ? std::string("none (reported)")
                                  : (c.at("limit_type") == "lower" ? ">= " : "<= ") + num(c.at("limit")) +
                                        unitSuffix(c.at("unit")))
      << " | " << c.at("source").get<std::string>() << " |\n";
  }
  if (!figures_note.empty()) o << "\nFigures were not drawn: " << figures_note << "\n";
  for (const json& g : r.at("regimes")) {
    const std::string name = g.at("name").get<std::string>();
    o << "\n## " << name << "\n\n" << g.at("description").get<std::string>() << " (`" << g.at("file").get<std::string>()
      << "`). Verdict: " << g.at("verdict").get<std::string>() << ".\n\n";
    if (figures_note.empty())
      o << "![" << name << ": criteria against speed](figures/" << criteriaFigureName(name) << ")\n\n"
        << "![" << name << ": time histories of the worst case](figures/" << worstCaseFigureName(name) << ")\n\n";
    o << "| speed, mph |";
    for (const json& id : g.at("criteria")) o << " " << id.get<std::string>() << " |";
    o << " settled | verdict |\n|---|";
    for (std::size_t k = 0; k < g.at("criteria").size(); ++k) o << "---|";
    o << "---|---|\n";
    for (const json& c : g.at("speeds")) {
      o << "| " << num(c.at("speed_mph")) << " |";
      for (const json& id : g.at("criteria")) {
        const json& x = c.at("criteria").at(id.get<std::string>());
        o << " " << num(x.at("value")) << (x.at("pass").is_boolean() && !x.at("pass").get<bool>() ? " **x**" : "") << " |";
      }
      o << " " << num(c.at("settled")) << " | " << (c.at("pass").get<bool>() ? "pass" : "**FAIL**") << " |\n";
    }
  }
  return o.str();
}

json compareResults(const json& a, const json& b, const std::string& label_a, const std::string& label_b) {
  if (a.at("suite") != b.at("suite"))
    throw ArgumentError("compare", "the results are of different suites ('" + a.at("suite").get<std::string>() +
                "' and '" + b.at("suite").get<std::string>() + "')");
  json out;
  out["suite"] = a.at("suite");
  out["designs"] = json::array();
  for (const auto& [label, r] : {std::pair<std::string, const json*>{label_a, &a}, {label_b, &b}})
    out["designs"].push_back({{"label", label}, {"vehicle", r->at("vehicle")}, {"engine", r->at("engine")},
                              {"damping", r->at("damping")}, {"truck_type", r->at("truck_type")},
                              {"verdict", r->at("verdict")}});
  out["regimes"] = json::array();
  for (const json& ga : a.at("regimes")) {
    const json* gb = nullptr;
    for (const json& g : b.at("regimes"))
      if (g.at("name") == ga.at("name")) gb = &g;
    if (!gb) throw ArgumentError("compare", "regime '" + ga.at("name").get<std::string>() + "' is missing from " + label_b);
    json jr = {{"name", ga.at("name")}, {"verdicts", {ga.at("verdict"), gb->at("verdict")}}, {"criteria", json::array()}};
    for (const json& idj : ga.at("criteria")) {
      const std::string id = idj.get<std::string>();
      const json& def = a.at("criteria").at(id);
      const bool lower = def.at("limit_type") == "lower";
      json jc = {{"criterion", id}, {"unit", def.at("unit")}, {"limit", def.at("limit")}, {"limit_type", def.at("limit_type")}};
      json values = json::array();
      for (const json* g : {&ga, gb}) {
        if (g->at("speeds").empty() || !g->at("speeds")[0].at("criteria").contains(id))
          throw ArgumentError("compare", "criterion " + id + " of regime " + ga.at("name").get<std::string>() +
                      " is missing from one of the results");
        const int w = worstSpeedOf(*g, id, lower);
        const json& x = g->at("speeds")[w].at("criteria").at(id);
        values.push_back({{"worst_value", x.at("value")}, {"speed_mph", g->at("speeds")[w].at("speed_mph")},
                          {"pass", x.at("pass")}});
      }
      jc["designs"] = values;
      jr["criteria"].push_back(jc);
    }
    out["regimes"].push_back(jr);
  }
  return out;
}

std::string compareMarkdown(const json& c, const std::string& figures_note) {
  std::ostringstream o;
  const std::string la = c.at("designs")[0].at("label").get<std::string>();
  const std::string lb = c.at("designs")[1].at("label").get<std::string>();
  o << "# Two designs through suite " << c.at("suite").get<std::string>() << "\n\n| design | vehicle | engine | damping | "
    << "trucks | verdict |\n|---|---|---|---|---|---|\n";
  for (const json& d : c.at("designs"))
    o << "| " << d.at("label").get<std::string>() << " | " << d.at("vehicle").get<std::string>() << " | "
      << d.at("engine").get<std::string>() << " | " << d.at("damping").get<std::string>() << " | "
      << d.at("truck_type").get<std::string>() << " | " << d.at("verdict").get<std::string>() << " |\n";
  if (!figures_note.empty()) o << "\nFigures were not drawn: " << figures_note << "\n";
  for (const json& g : c.at("regimes")) {
    const std::string name = g.at("name").get<std::string>();
    o << "\n## " << name << " (" << g.at("verdicts")[0].get<std::string>() << " / " << g.at("verdicts")[1].get<std::string>()
      << ")\n\n";
    if (figures_note.empty()) o << "![" << name << "](figures/" << compareFigureName(name) << ")\n\n";
    o << "| criterion | limit | " << la << ": worst (at mph) | " << lb << ": worst (at mph) |\n|---|---|---|---|\n";
    for (const json& k : g.at("criteria")) {
      o << "| " << k.at("criterion").get<std::string>() << " | "
        << (k.at("limit").is_null() ? std::string("none")
                                    : (k.at("limit_type") == "lower" ? ">= " : "<= ") + num(k.at("limit")) +
                                          unitSuffix(k.at("unit")))
        << " |";
      for (const json& d : k.at("designs"))
        o << " " << num(d.at("worst_value")) << " (" << num(d.at("speed_mph")) << ") " << verdictText(d.at("pass")) << " |";
      o << "\n";
    }
  }
  return o.str();
}

}  // namespace railcar::studies
