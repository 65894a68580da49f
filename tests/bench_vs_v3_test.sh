#!/usr/bin/env bash
# scripts/bench-vs-v3.sh on stand-ins for impulse and v3bench that print known figures, so the
# goal table's arithmetic (better of two runs, per-pair ratios, the goal, the cheapest setting at
# equal or better error) is checked against values worked out by hand. Exits 77 (skipped)
# without jq. Usage: tests/bench_vs_v3_test.sh
set -euo pipefail
command -v jq >/dev/null || { echo "bench-vs-v3 test: jq not installed, skipped"; exit 77; }
script="$(cd "$(dirname "$0")/.." && pwd)/scripts/bench-vs-v3.sh"
work=$(mktemp -d /tmp/impulse-bench-vs-v3-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "bench-vs-v3 test: FAIL: $*" >&2; exit 1; }

# Each stand-in counts its calls per scene: the first call is round 1, the second round 2.
cat >"$work/impulse" <<'STAND_IN'
#!/usr/bin/env bash
while (($#)); do [[ $1 == --scene ]] && scene=$2; shift; done
n=$(( $(cat "$STATE/impulse-$scene" 2>/dev/null || echo 0) + 1 )); echo $n >"$STATE/impulse-$scene"
profile='"profile": {"phases": [{"phase": "broad_phase", "us_per_step": 250, "share": 0.25},
  {"phase": "solve", "us_per_step": 750, "share": 0.75}], "sum_us_per_step": 1000}'
row() { echo "{\"engine\": \"$1\", \"default\": $2, \"label\": \"$3\", \"us_per_step\": $4, \"metrics\": {$5}${6:+, $6}}"; }
case $scene in
  pour-1000) t=$([[ $n == 1 ]] && echo 1200 || echo 1000)
    rows="$(row impulse true default $t '"max_penetration": 0.074' "$profile"), $(row box2d true default 900 '"max_penetration": 0.01'),
      $(row impulse false substeps=1 500 '"max_penetration": 0.488'), $(row impulse false substeps=8 1800 '"max_penetration": 0.086')" ;;
  pyramid-20)
    rows="$(row impulse true default 90 '"max_drift": 0.02, "stands": true' "$profile"),
      $(row impulse false substeps=1 50 '"max_drift": 0.01, "stands": false')" ;;
  elastic-gas-100) rows="$(row impulse true default 30 '"energy_drift": 6.3e-14' "$profile")" ;;
esac
echo "{\"rows\": [$rows]}"
STAND_IN
cat >"$work/v3bench" <<'STAND_IN'
#!/usr/bin/env bash
n=$(( $(cat "$STATE/v3-$1" 2>/dev/null || echo 0) + 1 )); echo $n >"$STATE/v3-$1"
case $1 in
  pour-1000) echo "{\"threshold\":-1,\"substeps\":4,\"us_per_step\":$([[ $n == 1 ]] && echo 1000 || echo 500),\"max_penetration\":0.154}"
    echo '{"threshold":-1,"substeps":2,"us_per_step":300,"max_penetration":0.25}' ;;
  pyramid-20) echo '{"threshold":-1,"substeps":4,"us_per_step":100,"max_drift":0.03,"stands":1}' ;;
  elastic-gas-100) echo '{"threshold":-1,"substeps":4,"us_per_step":30,"energy_drift":0.9999}'
    echo '{"threshold":0,"substeps":4,"us_per_step":10,"energy_drift":0.6}' ;;
esac
STAND_IN
chmod +x "$work/impulse" "$work/v3bench"
mkdir "$work/state"

out=$(STATE="$work/state" IMPULSE="$work/impulse" "$script" "$work/v3bench" 2>"$work/err") || fail "exit $?: $(cat "$work/err")"
expect() { grep -qxF -- "$1" <<<"$out" || fail "missing line: $1"$'\n'"in:"$'\n'"$out"; }
# pour: impulse 1200 then 1000 us, v3 1000 then 500: ratios 1.2 and 2.0, bests 1000 / 500 = 2.
# The cheapest impulse point at an overlap <= 0.154 in run 1 is the default (1200 / 1000 = 1.2x).
expect "| pour-1000 | max_penetration | 1000 us (1200 us), 0.074 | 500 us (1000 us), 0.154 | 1.20, 2.00 | 2.00 | no | default: 1200 us, 1.2x |"
# pyramid: 90 / 100 us at less drift, standing; the 1-sub-step point drifts less but falls.
expect "| pyramid-20 | max_drift | 90.0 us (90.0 us), 0.02, stands | 100 us (100 us), 0.03, stands | 0.90, 0.90 | 0.90 | yes | default: 90 us, 0.9x |"
# gas: v3's row with threshold 0 is not its default; equal times meet the goal (at most 1x).
expect "| elastic-gas-100 | energy_drift | 30.0 us (30.0 us), 6.3e-14 | 30.0 us (30.0 us), 0.9999 | 1.00, 1.00 | 1.00 | yes | default: 30 us, 1x |"
expect "| scene | broad phase | solve | sum | us/step (timed) |"
expect "| pour-1000 | 250 (25%) | 750 (75%) | 1000 | 1000 |"  # run 2's: impulse's better time
grep -q "not by impulse" <<<"$out" || fail "the table does not say who ran Box2D v3"

# Without v3bench: a message and exit 2.
if "$script" "$work/missing" 2>"$work/err"; then fail "ran without v3bench"; fi
grep -q "v3bench not found" "$work/err" || fail "no message for a missing v3bench: $(cat "$work/err")"
echo "bench-vs-v3 test: ok"
