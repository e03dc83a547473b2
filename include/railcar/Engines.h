#pragma once
// railcar's public C++ API (docs/library.md), part 2: the dynamics engines by name.
//
// The table of engines (engines/EngineRegistry.h): engineRegistry() lists each engine's name
// ("closedform": the paper's equations; "simbody": the Simbody multibody model), its one
// default dopri5 tolerance (the same as the CLI's), the car-body models it builds and the engine
// settings it reads; makeEngine(name, vehicle, scenario, settings) builds one. An Engine
// (sim/Engine.h) is the per-run state: one per run or thread, never shared between threads.
// Simbody's own headers are not part of this API and need not be found by its users.
#include "engines/EngineRegistry.h"
#include "railcar/Model.h"

namespace railcar {

/// makeEngine() for a loaded model: the engine `engine_name` on its vehicle, scenario and settings.
std::unique_ptr<Engine> makeEngineFor(const Model& model, const std::string& engine_name);

}  // namespace railcar
