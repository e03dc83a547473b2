// Random tracks built on several threads at once (sweeps, Python threads, railcar.study) are the
// same tracks as those built one at a time: FFTW's planner is serialized (core/FftwPlannerLock.h).
// Without the lock this test failed or crashed now and then: two runs of railcar.study on threads
// differed from the same runs in separate processes (python/tests/test_study.py).
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "track/RandomTrack.h"

namespace railcar {
namespace {

RandomSpec spec(std::uint64_t seed) {
  RandomSpec s;
  s.fra_class = 3;
  s.seed = seed;
  s.period_in = 2.0 * 5280.0 * 12.0;   // 2 miles: a plan of 56320 points, planned in a few ms
  return s;
}

TEST(RandomTrackThreads, TracksBuiltOnFourThreadsAtOnceEqualTracksBuiltAlone) {
  constexpr int kThreads = 4, kRounds = 8;
  std::vector<SampledTrack> alone;
  for (int t = 0; t < kThreads; ++t) alone.push_back(synthesizeRandomTrack(spec(std::uint64_t(t + 1))));
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int r = 0; r < kRounds; ++r) {
        const SampledTrack s = synthesizeRandomTrack(spec(std::uint64_t(t + 1)));
        for (int c = 0; c < 4; ++c)
          if (s.channel(c) != alone[t].channel(c)) ++mismatches[t];
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

}  // namespace
}  // namespace railcar
