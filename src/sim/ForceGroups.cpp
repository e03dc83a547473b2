#include "sim/ForceGroups.h"

#include "core/Error.h"

namespace railcar {

ForceGroup parseForceGroup(const std::string& name) {
  std::string expected;
  for (ForceGroup g : kForceGroups) {
    if (name == forceGroupName(g)) return g;
    expected += (expected.empty() ? "" : ", ") + std::string(forceGroupName(g));
  }
  throw Error("unknown force group '" + name + "' (expected: " + expected + ")");
}

}  // namespace railcar
