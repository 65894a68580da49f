#!/usr/bin/env bash
# Builds impulse and every test with AddressSanitizer and UndefinedBehaviorSanitizer in
# ./build-asan (its own folder) and runs the whole test suite there. Any report fails the run:
# UBSan halts on its first finding, ASan on any memory error, LeakSanitizer on any leak.
#
# Leak suppressions (tests/sanitizers/lsan.supp) cover only Mesa and LLVM, which the render tests
# load through OSMesa/llvmpipe and which keep allocations alive until the process exits; never
# the project's own code.
#
#   scripts/sanitize.sh              # configure, build, run ctest
#   scripts/sanitize.sh -R render    # extra arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${SANITIZE_BUILD_JOBS:-$(nproc)}"
# libstdc++ assertions as well: an empty optional read or an index out of range is a finding too.
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -D_GLIBCXX_ASSERTIONS"

cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build build-asan -j"$jobs"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
ctest --test-dir build-asan --output-on-failure -j2 "$@"
