// The commands' documents (include/railcar/Reports.h), for the CLI and Python alike.
#include "railcar/Reports.h"

#include "core/Error.h"
#include "output/CsvWriter.h"
#include "output/ResultFolder.h"
#include "railcar/Options.h"

namespace railcar {

nlohmann::json runSummaryDocument(const VehicleParameters& vehicle, const Scenario& scenario, const Engine& engine,
                                  const IntegratorOptions& io, const RunResult& r, nlohmann::json summary) {
  nlohmann::json doc = std::move(summary);
  doc["run"] = {{"engine", engine.name()},
                {"vehicle_file", vehicle.source_file},
                {"scenario", scenario.name},
                {"scenario_file", scenario.source_file},
                {"track_file", scenario.track.source_file},
                {"speed_mph", scenario.speed_mph},
                {"duration_s", r.series.time().back()},
                {"damping", dampingName(vehicle.damping.model)},
                {"truck_type", truckTypeName(vehicle.damping.truck_type)},   // docs/damping.md
                {"carbody", carBodyModelName(vehicle.carbody.model)},   // docs/flexible.md
                {"freight_location", scenario.freight.name},
                {"integrator", integratorName(io.kind)},
                {"rtol", io.relative_tolerance},
                {"event_location", io.locate_events},
                {"stick_slip_location", io.locate_stick_slip},
                {"force_evaluations", r.evaluations},
                {"steps", r.steps},
                {"rejected_steps", r.rejected_steps},
                {"events", r.events},
                {"event_restarts", r.event_restarts},
                {"wall_time_s", r.wall_time_s}};
  return doc;
}

std::string writeRunFolder(const std::string& dir, const TimeSeries& series, const nlohmann::json& doc,
                           const std::string& option) {
  ResultFolder folder(dir, runFolderEntries(), option);
  writeTimeSeriesCsv(series, folder.file("timeseries.csv"));
  writeTextFileAtomically(folder.file("summary.json"), doc.dump(2) + "\n");
  folder.commit();
  return folder.destination();
}

nlohmann::json staticEquilibriumReport(const StaticState& st, const VehicleParameters& vehicle,
                                       const Scenario& scenario) {
  auto value = [&](const std::string& n) { return st.channel(n); };
  nlohmann::json j;
  j["engine"] = st.engine;
  j["vehicle_file"] = vehicle.source_file;
  j["freight_location"] = scenario.freight.name;
  // vertical displacement of each body from its free-length position, in (negative = down)
  j["carbody_z_in"] = value("carbody_vertical_in");
  j["bolster_front_z_in"] = value("bolster_front_vertical_in");
  j["bolster_rear_z_in"] = value("bolster_rear_vertical_in");
  j["truck_front_z_in"] = value("truck_front_vertical_in");
  j["truck_rear_z_in"] = value("truck_rear_vertical_in");
  j["freight_z_in"] = value("freight_vertical_in");
  j["carbody_roll_deg"] = value("carbody_roll_deg");
  j["carbody_pitch_deg"] = value("carbody_pitch_deg");
  // static side-bearing clearances (DELGAP's gaps)
  for (const char* n : {"front_left", "front_right", "rear_left", "rear_right"}) {
    const std::string key = std::string("sidebearing_") + n + "_clearance_in";
    j[key] = value(key);
  }
  j["centerplate_front_lb"] = value("centerplate_front_lb");
  j["centerplate_rear_lb"] = value("centerplate_rear_lb");
  j["wheel_front_lead_left_lb"] = value("wheel_front_lead_left_lb");
  j["spring_front_left_compression_in"] = value("spring_front_left_compression_in");
  return j;
}

nlohmann::json modesReport(const ModelModes& m, const VehicleParameters& vehicle, const Scenario& scenario) {
  nlohmann::json j = analysis::modesJson(m.modes);
  j["engine"] = m.engine;
  j["vehicle_file"] = vehicle.source_file;
  j["freight_location"] = scenario.freight.name;
  j["damping"] = "viscous";
  j["damping_speed_mph"] = scenario.speed_mph;
  return j;
}

nlohmann::json sweepReport(const analysis::SweepResult& r, const VehicleParameters& vehicle, const Scenario& scenario,
                           const IntegratorOptions& io) {
  nlohmann::json j = analysis::sweepJson(r);
  j["vehicle_file"] = vehicle.source_file;
  j["scenario_file"] = scenario.source_file;
  j["freight_location"] = scenario.freight.name;
  j["damping"] = dampingName(vehicle.damping.model);
  j["rtol"] = io.relative_tolerance;
  j["event_location"] = io.locate_events;            // summary.json's run keys of the same name
  j["stick_slip_location"] = io.locate_stick_slip;
  return j;
}

}  // namespace railcar
