#!/usr/bin/env bash
# Fuzzes the lesson loader: builds tests/fuzz/fuzz_lesson with clang's libFuzzer, ASan and UBSan
# in ./build-fuzz (its own folder: nothing in ./build changes) and runs it for SECONDS (default
# 60), from the bundled lessons and tests/data/bad as seeds. Exits non-zero when it finds a
# crash, a sanitizer report, a hang (> 30 s per input) or runaway memory; the input that did it
# is saved as build-fuzz/findings/crash-* (or timeout-*, oom-*): make it a file in
# tests/data/bad, or a test case, before fixing it.
#
#   scripts/fuzz.sh          # 60 s, as CI runs it
#   scripts/fuzz.sh 1800     # half an hour
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
jobs="${FUZZ_BUILD_JOBS:-$(nproc)}"

mkdir -p build-fuzz
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DIMPULSE_FUZZ=ON -DBUILD_TESTING=OFF > build-fuzz/configure.log 2>&1 ||
  { cat build-fuzz/configure.log; exit 1; }
cmake --build build-fuzz --target fuzz_lesson -j"$jobs"

# New inputs go to the first folder (kept between runs); the seed folders are only read.
mkdir -p build-fuzz/corpus build-fuzz/findings
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
./build-fuzz/tests/fuzz/fuzz_lesson -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
  -dict=tests/fuzz/lesson.dict -artifact_prefix=build-fuzz/findings/ -print_final_stats=1 \
  build-fuzz/corpus lessons tests/data/bad
