#pragma once
// `railcar run --plot`: draws the figures of a run directory with the plotting tool
// tools/plot.py (docs/plots.md), run by Debian's /usr/bin/python3 with python3-matplotlib.
#include <ostream>
#include <string>

namespace railcar::app {

/// What happened to the figures.
enum class PlotStatus {
  Plotted,       // tools/plot.py run DIR succeeded (it printed the files it wrote)
  Unavailable,   // no interpreter, or it cannot import matplotlib/numpy: a one-line note was printed
  Failed,        // tools/plot.py failed or could not be started: reported on `diagnostics`
};

/// The interpreter used for plotting: $RAILCAR_PLOT_PYTHON if set and non-empty, else
/// /usr/bin/python3 (Debian's, which has python3-matplotlib; a python3 on PATH may not).
std::string plotInterpreter();

/// The plotting tool: dataDirectory()/tools/plot.py (core/DataDirectory.h).
std::string plotScript();

/// Runs `INTERPRETER tools/plot.py run DIR` (its stdout and stderr are the process's),
/// after checking that the interpreter exists and can import matplotlib and numpy. Never
/// throws: notes and failures are written to `diagnostics` as one line each, so that
/// plotting never changes the outcome of the run that wrote DIR.
PlotStatus plotRunDirectory(const std::string& dir, std::ostream& diagnostics);

/// The same for another figure kind of tools/plot.py ("compare", "sweep"): `plot.py KIND DIR`.
/// `quiet`: the tool's own output (the files it wrote) is discarded (e.g. under --json).
PlotStatus plotDirectory(const std::string& kind, const std::string& dir, std::ostream& diagnostics,
                         bool quiet = false);

}  // namespace railcar::app
