#pragma once
// How the program in front of the library spells the library's inputs in messages (GUIDE: lower
// layers never name a CLI flag). A library message that points the user at an input ("use the
// simbody engine") names it by the library's name through spellInput("engine", "simbody"); the
// program sets its spelling once at start-up, before any thread runs: the CLI gives
// "--engine simbody" (src/app/Cli.cpp), Python "engine='simbody'" (python/src/Module.cpp). Without
// one (a C++ user of the library) the library's own names: "engine = simbody".
#include <string>

#include "core/Error.h"

namespace railcar {

/// The input `argument` (the library's name, e.g. "speed_mph") with `value` ("" for the input alone).
using InputSpelling = std::string (*)(const std::string& argument, const std::string& value);

/// Sets the program's spelling (nullptr: the library's own). Call before any run starts.
void setInputSpelling(InputSpelling spelling);

/// The input as the user knows it: the program's spelling, else "ARGUMENT" or "ARGUMENT = VALUE".
std::string spellInput(const std::string& argument, const std::string& value = "");

/// An ArgumentError as the user reads it, with the input in the program's spelling:
/// "SPELLING: MESSAGE" (SPELLING = spellInput(argument, value)), e.g. "--class 7: classes 6 and ...".
std::string argumentMessage(const ArgumentError& e);

/// What a program prints for an exception: argumentMessage() of an ArgumentError, else what().
std::string userMessage(const std::exception& e);

}  // namespace railcar
