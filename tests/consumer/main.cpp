// The consumer of tests/consumer/CMakeLists.txt: the public API (include/railcar/) from an
// installed railcar. Prints what run.cmake checks; any exception fails it.
#include <cstdio>
#include <exception>

#include <railcar/railcar.h>

int main() {
  try {
    std::printf("version %s\n", railcar::libraryVersion());
    std::printf("engines %s\n", railcar::engineNameList().c_str());
    // the shipped car on the rocking scenario, 0.2 s (41 samples of 0.005 s), with a vehicle and a scenario override
    const railcar::Model model = railcar::loadModelFiles(
        "", "rocking", {{"scenario.duration_s", "0.2"}, {"carbody.weight_lb", "200000"}});
    railcar::RunOptions options;
    options.engine = "closedform";
    const railcar::RunResult r = railcar::runModel(model, options);
    const nlohmann::json summary = railcar::summarizeRun(r);
    std::printf("samples %zu max_roll_pp_deg %.6g\n", r.series.size(), summary.at("max_roll_pp_deg").get<double>());
    // Simbody inside the library (its headers need -UNDEBUG there, not here)
    const railcar::StaticState s = railcar::staticState(model, "simbody");
    std::printf("simbody static carbody_vertical_in %.4f\n", s.channel("carbody_vertical_in"));
    // the regime suite of `railcar regimes` from the installed models (railcar/Regimes.h)
    const railcar::studies::Suite suite =
        railcar::studies::loadSuite(railcar::modelsDirectory() + "/suites/tangent-track.yaml");
    std::printf("suite %s regimes %zu not_modeled %zu\n", suite.name.c_str(), suite.regimes.size(),
                suite.not_modeled.size());
    // an unknown override key is an error naming the key
    try {
      railcar::loadVehicleFile("", {{"carbody.weight_lbs", "1"}});
      std::printf("no error for a bad key\n");
      return 1;
    } catch (const railcar::Error& e) {
      std::printf("bad key: %s\n", e.what());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
