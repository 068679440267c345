#!/usr/bin/env bash
# Fuzzes the case loader (tests/fuzz/fuzz_case_loader.cpp) with libFuzzer for SECONDS (default
# 30, what CI runs), built with clang 14 in build-fuzz/. Starts from the checked-in corpus and
# the malformed cases of tests/data/bad-cases;
# inputs it finds go to build-fuzz/corpus (the checked-in corpus is only read). A finding (crash,
# sanitizer report, uncaught exception, hang, round trip that changes the case) is written to
# build-fuzz/findings/ and fails the script. Longer runs by hand: docs/fuzzing.md.
# Usage: scripts/fuzz.sh [SECONDS] [extra libFuzzer flags...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift || true
build=build-fuzz
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPDP_FUZZ=ON -DPDP_NATIVE=OFF > "$build.log" 2>&1 || { cat "$build.log"; exit 1; }
fi
cmake --build "$build" -j"$(nproc)" --target fuzz_case_loader >> "$build.log" 2>&1 ||
  { tail -n 60 "$build.log"; exit 1; }
mkdir -p "$build/corpus" "$build/findings"
# One job; -timeout: a single input that takes 10 s is a hang; -rss_limit_mb: a memory blow-up.
"$build/tests/fuzz/fuzz_case_loader" "$build/corpus" tests/fuzz/corpus tests/data/bad-cases \
  -dict=tests/fuzz/case.dict -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$build/findings/" -print_final_stats=1 "$@" > "$build/fuzz.log" 2>&1 || {
  tail -n 80 "$build/fuzz.log"
  echo "fuzz: FINDING, reproducer in $build/findings/ (rerun: $build/tests/fuzz/fuzz_case_loader FILE)"
  exit 1
}
grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/fuzz.log" | tr '\n' ' '
echo
echo "fuzz: ok, ${seconds} s, no finding (log in $build/fuzz.log)"
