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
for file in test_stability.cpp test_non_finite.cpp test_determinism.cpp; do
  "$tests" --source-file="*$file" --no-version | sed -n 's/^FIGURE | /| /p'
done
# The extremes that need the time-stepped solver (issue 5), not measured here.
echo "| heavy box resting on a light one (1e6:1) | stepped mode: see issue 5/lead | - | a 1000:1 box stack fails within 0.2 s at 60 Hz |"
echo "| 1e6 steps: energy drift, resting stacks | stepped mode: see issue 5/lead | - | 100 elastic circles lose 28.7% of their energy in 10,000 steps |"
