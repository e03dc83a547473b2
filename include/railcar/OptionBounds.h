#pragma once
// railcar's public C++ API (docs/library.md): the admissible ranges of the run and analysis
// options that no input file has (the scenario's speed and duration use scenario/ScenarioBounds.h):
// one table for the CLI (its validator checkedNumber(), app/CommonOptions.h) and Python (its
// keywords), docs/reliability.md "Input ranges".
#include "core/NumberRange.h"
#include "scenario/ScenarioBounds.h"   // scenario_bounds::kSpeed, kDuration

namespace railcar::option_bounds {

/// RK4 step: below 1e-7 s a 15 s run takes 6e8 evaluations; above 1e-2 s it misses the
/// 10-100 Hz wheel-rail modes (docs/numerics.md).
inline const NumberRange kStep{1e-7, 1e-2, "s", "RK4 step"};
/// dopri5 tolerance: tighter than 1e-12 is below round-off; looser than 1e-2 is no accuracy.
inline const NumberRange kRtol{1e-12, 1e-2, "", "relative tolerance"};
inline const NumberRange kRepeat{1, 100, "", "runs", true};
inline const NumberRange kJobs{1, 256, "", "parallel runs", true};
inline const NumberRange kTop{1, 10000, "", "rows", true};
/// --verify-cases / verify_cases: the cases a study reruns on a reference engine (a sweep has at most 1000 runs)
inline const NumberRange kVerifyCases{1, 1000, "", "rerun cases", true};
/// audit: each state costs ~2 x (1 + groups) evaluations of each engine
inline const NumberRange kAuditStates{1, 100000, "", "random states", true};
/// audit: a perturbation of every q (in, rad) and qdot; 1 rad of roll is already no small motion
inline const NumberRange kAuditAmplitude{1e-9, 1.0, "in, rad", "a small perturbation"};
inline const NumberRange kAngleLength{1e-3, 1e4, "in", "a length of the car's size"};
/// spectrum: times within a run (ScenarioBounds' one hour, with margin)
inline const NumberRange kSpectrumTime{1e-6, 1e5, "s", "a time within a run"};
inline const NumberRange kSpectrumStart{0.0, 1e5, "s", "a time within a run"};
/// damping: wedge motion x = A sin(2 pi f t)
inline const NumberRange kDampingFrequency{1e-3, 1e3, "Hz", "a suspension motion"};
inline const NumberRange kDampingAmplitude{1e-6, 10.0, "in", "within the spring travel"};

}  // namespace railcar::option_bounds
