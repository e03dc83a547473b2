#pragma once
// FFTW's planner is not thread-safe (FFTW 3.3 manual, section 5.4 "Thread safety": only
// fftw_execute may be called from several threads at once): every fftw_plan_* and
// fftw_destroy_plan in railcar holds this one lock, so runs on several threads (sweeps, Python
// threads, railcar.study) may synthesize random tracks, filter geometry and take spectra at the
// same time. Found by python/tests/test_study.py: two threads building random tracks gave runs
// that differed from the same runs in separate processes.
#include <mutex>

namespace railcar {

inline std::mutex& fftwPlannerMutex() {
  static std::mutex m;
  return m;
}

}  // namespace railcar
