#include "app/RunReports.h"

#include "app/ResultFolder.h"
#include "core/Error.h"
#include "output/CsvWriter.h"

namespace railcar::app {

nlohmann::json runSummaryDocument(const Loaded& l, const Engine& engine, const std::string& integrator_method,
                                  const IntegratorOptions& io, const RunResult& r, nlohmann::json summary) {
  nlohmann::json doc = std::move(summary);
  doc["run"] = {{"engine", engine.name()},
                {"vehicle_file", l.vehicle.source_file},
                {"scenario", l.scenario.name},
                {"scenario_file", l.scenario.source_file},
                {"track_file", l.scenario.track.source_file},
                {"speed_mph", l.scenario.speed_mph},
                {"duration_s", r.series.time().back()},
                {"damping", dampingName(l.vehicle.damping.model)},
                {"truck_type", truckTypeName(l.vehicle.damping.truck_type)},   // docs/damping.md
                {"carbody", carBodyModelName(l.vehicle.carbody.model)},   // docs/flexible.md
                {"freight_location", l.scenario.freight.name},
                {"integrator", integrator_method},
                {"rtol", io.relative_tolerance},
                {"event_location", io.locate_events},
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

nlohmann::json staticEquilibriumReport(Engine& engine, const Loaded& l) {
  // the paper's static state: level track (App. A origin convention: free-length positions)
  const Eigen::VectorXd q = engine.staticEquilibrium(RailInputs{});
  std::vector<double> ch;
  engine.channels(0.0, engine.stateAtRest(q), ch);
  const auto names = engine.channelNames();
  auto value = [&](const std::string& n) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return ch[i];
    throw Error("static: missing channel " + n);
  };
  nlohmann::json j;
  j["engine"] = engine.name();
  j["vehicle_file"] = l.vehicle.source_file;
  j["freight_location"] = l.scenario.freight.name;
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

analysis::ModesResult linearModes(Engine& engine, const VehicleParameters& vehicle,
                                  std::optional<double> angle_length_in) {
  analysis::ModesOptions opt;
  if (angle_length_in)
    opt.angle_length_in = *angle_length_in;
  else
    opt.coordinate_scale_in = analysis::radiusOfGyrationScales(vehicle);
  // a flexible car body's joint angles (docs/flexible.md): the car body's roll radius of gyration for
  // a twist, its pitch radius of gyration for a bending joint (the car body's q4 = psi1, q5 = phi1)
  if (!opt.coordinate_scale_in.empty()) {
    const std::vector<std::string> names = engine.coordinateNames();
    const double roll_scale = opt.coordinate_scale_in[3], pitch_scale = opt.coordinate_scale_in[4];
    for (std::size_t i = opt.coordinate_scale_in.size(); i < names.size(); ++i)
      opt.coordinate_scale_in.push_back(names[i].find("_bending_") != std::string::npos ? pitch_scale : roll_scale);
  }
  return analysis::computeModes(engine, opt);
}

nlohmann::json modesReport(const analysis::ModesResult& r, const Engine& engine, const Loaded& model) {
  nlohmann::json j = analysis::modesJson(r);
  j["engine"] = engine.name();
  j["vehicle_file"] = model.vehicle.source_file;
  j["freight_location"] = model.scenario.freight.name;
  j["damping"] = "viscous";
  j["damping_speed_mph"] = model.scenario.speed_mph;
  return j;
}

nlohmann::json sweepReport(const analysis::SweepResult& r, const Loaded& model, double rtol) {
  nlohmann::json j = analysis::sweepJson(r);
  j["vehicle_file"] = model.vehicle.source_file;
  j["scenario_file"] = model.scenario.source_file;
  j["freight_location"] = model.scenario.freight.name;
  j["damping"] = dampingName(model.vehicle.damping.model);
  j["rtol"] = rtol;
  return j;
}

}  // namespace railcar::app
