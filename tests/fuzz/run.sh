#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 in BUILD_DIR (default build/fuzz) and runs each for a
# bounded time on a copy of its seed corpus (tests/corpus/TARGET: the shipped files, the malformed
# cases and every input a past run found; never modified here). Exit 0: no crash, no sanitizer
# report, no timeout; else the failing input is in BUILD_DIR/findings/ (add it to tests/corpus/
# once fixed). Without clang++-14 it says so and exits 0 (the test is then skipped by ctest).
#   tests/fuzz/run.sh [BUILD_DIR] [RUNS_PER_TARGET] [SECONDS_PER_TARGET]
# Default (CI): 3000 mutated inputs per target from the fixed seed 1, so a run is repeatable
# (the same code and corpus give the same inputs, a finding fails every time, never by chance).
# With SECONDS_PER_TARGET: a time-bounded exploration from a random seed instead (finds more;
# copy its findings into tests/corpus/ once fixed).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build/fuzz}"
runs="${2:-3000}"
seconds="${3:-}"
if ! command -v clang++-14 >/dev/null; then
  echo "fuzz: clang++-14 not installed (tools/install-deps.sh installs it); skipped"
  exit 77
fi
cmake -S "$root/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
cmake --build "$build" -j2 >/dev/null
mkdir -p "$build/findings"
status=0
for target in vehicle scenario csv track geometry testspec; do
  work="$build/corpus-$target"
  rm -rf "$work" && mkdir -p "$work"
  cp "$root/tests/corpus/$target/"* "$work/"
  # the regression inputs first, each once, then the bounded exploration
  if ! "$build/fuzz_$target" -runs=0 -artifact_prefix="$build/findings/$target-" "$work" >"$build/$target.log" 2>&1; then
    echo "fuzz: $target: a corpus input fails (see $build/$target.log)"; status=1; continue
  fi
  if [ -n "$seconds" ]; then budget=(-max_total_time="$seconds"); else budget=(-runs="$runs" -seed=1); fi
  if ! "$build/fuzz_$target" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
       -artifact_prefix="$build/findings/$target-" -print_final_stats=1 "$work" >>"$build/$target.log" 2>&1; then
    echo "fuzz: $target: finding in $build/findings (log $build/$target.log)"; status=1
  fi
  executed=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/$target.log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  echo "fuzz: $target: $executed inputs${seconds:+ in $seconds s}, corpus $(ls "$work" | wc -l) files"
done
exit $status
