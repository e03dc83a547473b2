#pragma once
// CSV output of a run and the atomic file writing used for every result file.
//
// Layout: one header line "time_s,<channel>,<channel>,...", then one line per
// sample. Numbers are written in the shortest form that reads back to the
// identical double (std::to_chars), so a write/read round trip is exact.
// Results are written completely or not at all: the text goes to a temporary
// file in the destination directory, which is renamed onto the destination
// only after everything has been written and flushed.
#include <string>

#include "output/TimeSeries.h"

namespace railcar {

/// Writes `series` to `path` as CSV (atomically). Throws railcar::Error, and
/// leaves no file behind, if any value is not finite:
///   "channel carbody_roll_deg is not finite at t = 1.234 s"
/// (for the time column itself: "time_s is not finite at sample N"), or if the
/// file cannot be written.
void writeTimeSeriesCsv(const TimeSeries& series, const std::string& path);

/// Reads a CSV written by writeTimeSeriesCsv (or any CSV with that layout).
/// Throws railcar::InputError ("PATH: WHERE: WHAT") for a file that cannot be
/// opened, is empty, lacks the time_s first column, has a duplicate or empty
/// channel name, a row with the wrong number of values, a value that is not a
/// finite number, or times that do not strictly increase.
TimeSeries readTimeSeriesCsv(const std::string& path);

/// Writes `contents` to `path` atomically (temporary file in the same
/// directory, flushed, then renamed). On failure throws railcar::Error naming
/// the path and the system's reason; the destination is left untouched.
void writeTextFileAtomically(const std::string& path, const std::string& contents);

}  // namespace railcar
