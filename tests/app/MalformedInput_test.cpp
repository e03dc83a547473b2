// The malformed-input classes of issue 15, one row each: the input (an edit of the shipped
// vehicle or scenario file, and the command line), the exit code and where the message points
// (the file and the key, or the option). A regression of any class fails its row.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/TempFiles.h"

namespace railcar::test {
namespace {

enum class File { None, Vehicle, Scenario };

struct Row {
  const char* defect;        // the class of issue 15 and the case
  File edited;               // which file the edit applies to
  std::string from, to;      // the edit (empty: none)
  std::string args;          // the command line (VEHICLE and SCENARIO are replaced by the files)
  int exit_code;
  std::string where;         // the message starts "railcar: error: " + where (FILE: replaced)
};

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

const std::string kDigits(100000, '1');

const std::vector<Row>& rows() {
  static const std::vector<Row> table = {
      // 1. a crash in the number parser
      {"1 digits weight", File::Vehicle, "weight_lb: 206000", "weight_lb: " + kDigits, "static --vehicle VEHICLE", 1,
       "FILE: carbody.weight_lb: expected a positive number (lb), got a number written with 100000 characters"},
      {"1 digits speed", File::Scenario, "speed_mph: 17.5", "speed_mph: " + kDigits,
       "run --quiet --scenario SCENARIO", 1, "FILE: speed_mph: expected a number from 1 to 150 mph"},
      {"1 yaml-cpp hang: ',' at document level (found by fuzz_scenario)", File::Scenario,
       "schema: railcar-scenario-1", "\"x\",\nschema: railcar-scenario-1", "run --quiet --scenario SCENARIO", 1,
       "FILE: line 6, column 4: YAML syntax error: unexpected ',' outside a flow collection"},
      {"1 yaml-cpp hang: ',' after a run of quotes (found by fuzz_vehicle)", File::Vehicle, "weight_lb: 206000",
       "weight_lb: 206000\n\"x\"\"x\"\"\",", "static --vehicle VEHICLE", 1,
       "FILE: line 20, column 9: YAML syntax error: unexpected ',' outside a flow collection"},
      // 2. hangs: bounded inputs
      {"2 speed 1e6", File::Scenario, "speed_mph: 17.5", "speed_mph: 1e6", "run --quiet --scenario SCENARIO", 1,
       "FILE: speed_mph: expected a number from 1 to 150 mph (speeds a freight car runs), got 1e6"},
      {"2 --speed-mph 1e-9", File::None, "", "", "run --quiet --speed-mph 1e-9", 1,
       "--speed-mph: expected a number from 1 to 150 mph (speeds a freight car runs), got 1e-9"},
      {"2 duration 1e7", File::Scenario, "duration_s: 15.0", "duration_s: 1e7", "run --quiet --scenario SCENARIO", 1,
       "FILE: duration_s: expected a number from 0.001 to 3600 s"},
      {"2 output interval 1e-9", File::Scenario, "output_interval_s: 0.005", "output_interval_s: 1e-9",
       "run --quiet --scenario SCENARIO", 1, "FILE: output_interval_s: expected a number from 1e-05 to 3600 s"},
      {"2 regularization 1e-300", File::Vehicle, "coulomb_regularization_velocity_in_per_s: 0.1",
       "coulomb_regularization_velocity_in_per_s: 1e-300", "static --vehicle VEHICLE", 1,
       "FILE: damping.coulomb_regularization_velocity_in_per_s: expected a number from 0.01 to 10 in/s"},
      {"2 stick-slip 1e308", File::Vehicle, "stick_slip_stiffness_lb_per_in: 100000",
       "stick_slip_stiffness_lb_per_in: 1e308", "static --vehicle VEHICLE", 1,
       "FILE: damping.stick_slip_stiffness_lb_per_in: expected a number from 1000 to 1e+08 lb/in"},
      {"2 sweep speeds 1e6", File::None, "", "", "sweep --quiet --speeds 1e6:1e6:1", 1,
       "--speeds: every speed must be a number from 1 to 150 mph (speeds a freight car runs), got 1e+06 mph"},
      {"2 sweep --verify-cases 0", File::None, "", "", "sweep --quiet --speeds 16:17:1 --verify-with simbody --verify-cases 0", 1,
       "--verify-cases: Value 0 not in range 1 to 1000"},
      {"2 sweep --verify-with unknown engine", File::None, "", "", "sweep --quiet --speeds 16:17:1 --verify-with bogus", 1,
       "--verify-with: bogus not in {closedform,simbody,compiled}"},
      {"2 regimes --verify-cases 0", File::None, "", "",
       "regimes --quiet --suite tangent-track --out /nonexistent/x --verify-with simbody --verify-cases 0", 2,
       "--verify-cases: Value 0 not in range 1 to 1000"},
      {"2 regimes --verify-with unknown engine", File::None, "", "",
       "regimes --quiet --suite tangent-track --out /nonexistent/x --verify-with bogus", 2,
       "--verify-with: bogus not in {closedform,simbody,compiled}"},
      {"2 audit states", File::None, "", "", "audit --states 100000000", 1,
       "--states: expected a whole number from 1 to 1e+05 (random states), got 100000000"},
      {"2 rk4 runaway", File::None, "", "", "run --quiet --integrator rk4 --step-s 1e-7", 1,
       "integrator: RK4 at a step of 1e-07 s over 15 s needs 6e+08 evaluations, more than the limit"},
      // 3. silently wrong results
      {"3 duration 1e12", File::Scenario, "duration_s: 15.0", "duration_s: 1e12", "run --quiet --scenario SCENARIO",
       1, "FILE: duration_s: expected a number from 0.001 to 3600 s"},
      {"3 output interval 1e-300", File::Scenario, "output_interval_s: 0.005", "output_interval_s: 1e-300",
       "run --quiet --scenario SCENARIO", 1, "FILE: output_interval_s: expected a number from 1e-05 to 3600 s"},
      {"3 --step-s nan", File::None, "", "", "run --quiet --step-s nan", 1,
       "--step-s: expected a number from 1e-07 to 0.01 s (RK4 step), got nan"},
      {"3 --step-s 1e-300", File::None, "", "", "run --quiet --step-s 1e-300", 1,
       "--step-s: expected a number from 1e-07 to 0.01 s (RK4 step), got 1e-300"},
      {"3 modes angle nan", File::None, "", "", "modes --angle-length-in nan", 1,
       "--angle-length-in: expected a number from 0.001 to 10000 in"},
      {"3 audit amplitude", File::None, "", "", "audit --amplitude 1e300", 1,
       "--amplitude: expected a number from 1e-09 to 1 in, rad (a small perturbation), got 1e300"},
      {"3 bench duration", File::None, "", "", "bench --duration-s 1e12", 1,
       "--duration-s: expected a number from 0.001 to 3600 s (at most one hour of simulated time), got 1e12"},
      {"3 damping frequency", File::None, "", "", "damping --frequency-hz 1e-300", 1,
       "--frequency-hz: expected a number from 0.001 to 1000 Hz (a suspension motion), got 1e-300"},
      {"3 damping amplitude inf", File::None, "", "", "damping --frequency-hz 1 --amplitude-in inf", 1,
       "--amplitude-in: expected a number from 1e-06 to 10 in (within the spring travel), got inf"},
      {"3 rtol nan", File::None, "", "", "sweep --speeds 17:18:1 --rtol nan", 1,
       "--rtol: expected a number from 1e-12 to 0.01 (relative tolerance), got nan"},
      // 5. one plausibility check for both engines
      {"5 center plate below the rail, closedform", File::Vehicle, "cg_above_rail_in: 98.5", "cg_above_rail_in: 1",
       "static --engine closedform --vehicle VEHICLE", 1, "FILE: carbody.cg_above_rail_in: expected a number > "},
      {"5 center plate below the rail, simbody", File::Vehicle, "cg_above_rail_in: 98.5", "cg_above_rail_in: 1",
       "static --engine simbody --vehicle VEHICLE", 1, "FILE: carbody.cg_above_rail_in: expected a number > "},
      {"5 tiny roll inertia, closedform", File::Vehicle, "roll_inertia_lb_in_s2: 1288800",
       "roll_inertia_lb_in_s2: 1", "static --engine closedform --vehicle VEHICLE", 1,
       "FILE: carbody.pitch_inertia_lb_in_s2: expected a number <= yaw + roll inertia"},
      {"5 tiny roll inertia, simbody", File::Vehicle, "roll_inertia_lb_in_s2: 1288800", "roll_inertia_lb_in_s2: 1",
       "static --engine simbody --vehicle VEHICLE", 1,
       "FILE: carbody.pitch_inertia_lb_in_s2: expected a number <= yaw + roll inertia"},
      {"5 gravity 1e308", File::Vehicle, "gravity_in_per_s2: 386.4", "gravity_in_per_s2: 1e308",
       "static --engine simbody --vehicle VEHICLE", 1, "FILE: gravity_in_per_s2: expected a number from 100 to 1000"},
      // 7. valid-looking inputs that failed deep inside
      {"7 beam with 40 segments", File::Vehicle, "segments: 4", "segments: 40",
       "static --carbody beam --vehicle VEHICLE", 0, ""},
      {"7 no column friction (0/0)", File::Vehicle, "column_friction_coefficient: 0.37", "column_friction_coefficient: 0",
       "damping --frequency-hz 1 --vehicle VEHICLE", 0, ""},
      // 8. messages of a static equilibrium that does not converge: coordinates and likely keys
      {"8 equilibrium, closedform", File::Vehicle, "stiffness_lb_per_in: 666000", "stiffness_lb_per_in: 1e-3",
       "static --engine closedform --vehicle VEHICLE", 1,
       "closedform: static equilibrium did not converge after 60 Newton steps (largest residual "},
      {"8 equilibrium, simbody", File::Vehicle, "stiffness_lb_per_in: 666000", "stiffness_lb_per_in: 1e-3",
       "static --engine simbody --vehicle VEHICLE", 1,
       "simbody: static equilibrium did not converge after 60 Newton steps (largest residual "},
  };
  return table;
}

TEST(MalformedInput, EveryClassExitsAsStatedNamingTheFileAndKey) {
  for (const Row& row : rows()) {
    TempDir dir;
    std::string args = row.args;
    std::string file;
    const std::string vehicle_text = readText(RAILCAR_SOURCE_DIR "/models/boxcar70.yaml");
    const std::string scenario_text = readText(RAILCAR_SOURCE_DIR "/models/scenarios/rocking.yaml");
    const std::string vehicle = dir.file("vehicle.yaml"), scenario = dir.file("scenario.yaml");
    writeText(vehicle, row.edited == File::Vehicle ? replaced(vehicle_text, row.from, row.to) : vehicle_text);
    writeText(scenario, row.edited == File::Scenario ? replaced(scenario_text, row.from, row.to) : scenario_text);
    if (row.edited == File::Vehicle) file = vehicle;
    if (row.edited == File::Scenario) file = scenario;
    args = replaceAll(replaceAll(args, "VEHICLE", vehicle), "SCENARIO", scenario);
    const CommandResult r = runRailcar("--version >/dev/null && cd " + dir.path() + " && " + RAILCAR_BINARY + " " + args);
    EXPECT_EQ(r.exit_code, row.exit_code) << row.defect << "\n" << r.err.substr(0, 500);
    if (row.exit_code != 0) {
      const std::string expected = "railcar: error: " + replaceAll(row.where, "FILE", file);
      EXPECT_EQ(r.err.substr(0, expected.size()), expected) << row.defect;
      if (row.defect[0] == '8')   // each coordinate named with the keys to check
        EXPECT_NE(r.err.find(" in or rad; check "), std::string::npos) << r.err;
    }
  }
}

}  // namespace
}  // namespace railcar::test

namespace railcar::test {
namespace {

TEST(MalformedInput, ASpectrumThatOverflowsIsAnErrorNotInfOrNull) {
  // issue 15: extreme inputs printed inf (JSON null) with exit 0
  TempDir dir;
  std::string csv = "time_s,x_g\n";
  for (int k = 0; k < 64; ++k) csv += std::to_string(0.01 * k) + "," + (k % 2 ? "1e300" : "-1e300") + "\n";
  writeText(dir.file("timeseries.csv"), csv);
  for (const char* json : {"", " --json"}) {
    const CommandResult r = runRailcar("spectrum --run " + dir.path() + " --channel x_g" + json);
    EXPECT_EQ(r.exit_code, 1) << r.out.substr(0, 200);
    EXPECT_EQ(r.err.rfind("railcar: error: spectrum: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(" is not finite (inf)"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

}  // namespace
}  // namespace railcar::test
