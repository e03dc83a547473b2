#pragma once
// The entries of the engine table (EngineRegistry.cpp lists them), one file per engine.
#include "engines/EngineRegistry.h"

namespace railcar::engines {

EngineInfo closedformEntry();   // ClosedFormEntry.cpp
EngineInfo simbodyEntry();      // SimbodyEntry.cpp
EngineInfo compiledEntry();     // CompiledEntry.cpp

}  // namespace railcar::engines
