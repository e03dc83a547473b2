#pragma once
// Factory of the Simbody engine for code that must not include Simbody's headers.
//
// Debian's Simbody 3.7 is built without NDEBUG, and the inline code of its headers must be
// compiled the same way (with NDEBUG the State's cache bookkeeping crashes in
// realizeTopology), so only the files of src/simbody/ and tests/simbody/ include Simbody,
// and CMakeLists.txt compiles them with -UNDEBUG (docs/simbody.md "Build").
#include <memory>

#include "model/VehicleParameters.h"
#include "scenario/Scenario.h"
#include "sim/Engine.h"

namespace railcar::simbody {

std::unique_ptr<Engine> makeSimbodyEngine(const VehicleParameters& vehicle, const Scenario& scenario,
                                          DampingModel damping);

}  // namespace railcar::simbody
