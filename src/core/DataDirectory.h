#pragma once
// Where the shipped data files are (models/ and tools/plot.py), without a compiled-in path:
// found from the binary that contains this code (the railcar program, a test, the Python
// module, another project's program), so an installed copy and a build tree both work
// (docs/library.md "Model directory").
#include <string>

namespace railcar {

/// The data directory DIR (holding DIR/models and DIR/tools): the first of
///   BIN/share/railcar, BIN/../share/railcar, BIN/../../share/railcar, ...
/// (BIN: the folder of the executable or shared object that contains this library, then of
/// the running program) that has a models/ folder. An installation has PREFIX/bin/railcar and
/// PREFIX/share/railcar/models; a build tree has BUILD/share/railcar/{models,tools}, links to
/// the source tree's folders made by CMake. Empty if none is found.
std::string dataDirectory();

}  // namespace railcar
