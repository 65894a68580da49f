#!/usr/bin/env bash
# Prints the README's table "What impulse promises at the extremes" from the stability suite's
# own output: each test prints a "FIGURE | extreme | criterion | measured | Box2D |" line
# (tests/stability_support.hpp) whether it passes or not. Paste the result into README.md.
#
#   scripts/stability-table.sh [BUILD_DIR]      # default ./build
set -euo pipefail
cd "$(dirname "$0")/.."
tests="${1:-build}/tests/stability_tests"
echo "| extreme | criterion | measured | Box2D 2.4 (../shared/FACTS.md) |"
echo "|---|---|---|---|"
for file in test_stability.cpp test_stability_stepped.cpp test_non_finite.cpp test_determinism.cpp; do
  "$tests" --source-file="*$file" --no-version | sed -n 's/^FIGURE | /| /p'
done
