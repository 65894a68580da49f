#!/usr/bin/env bash
# Prints the final-state hash of every bundled lesson as the C++ lines of kStoredHashes in
# tests/test_determinism.cpp. Run it only when a change is meant to move the bits of a lesson's
# end state (a solver change, a new or edited lesson), paste its output between the
# "state-hashes: begin/end" markers, and say in the commit why the hashes changed.
#
#   scripts/state-hashes.sh [BUILD_DIR]      # default ./build
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${1:-build}/impulse"
for lesson in lessons/*.toml; do
  printf '    {"%s", "%s"},\n' "$(basename "$lesson")" "$("$exe" solve "$lesson" --state-hash)"
done
