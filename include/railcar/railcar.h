#pragma once
// railcar, the freight-car dynamics library (docs/library.md): the whole public API.
//   railcar/Model.h     loading vehicles and scenarios with overrides by dotted key; Model
//   railcar/Engines.h   the engine table, engines by name
//   railcar/Run.h       a run with options; its result and summary
//   railcar/Analyses.h  static, modes, compare, audit, sweep
//   railcar/Regimes.h   the service-worthiness study of a regime suite
// Link the CMake target railcar::railcar (find_package(railcar)).
#include "railcar/Analyses.h"
#include "railcar/Engines.h"
#include "railcar/Model.h"
#include "railcar/Regimes.h"
#include "railcar/Run.h"

namespace railcar {
/// The library's version, "MAJOR.MINOR.PATCH" (the CMake project's).
const char* libraryVersion();
}  // namespace railcar
