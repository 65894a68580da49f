#!/usr/bin/env bash
# Prints, as Markdown, issue 15's goal table: impulse's stepped solver at its defaults against
# Box2D v3 at its defaults on pour-1000, pyramid-20 and elastic-gas-100, and where impulse's
# step spends its time. Box2D v3 is not part of impulse (not in Debian): its `v3bench`, built
# outside this project, runs the same three scenes built the same way and prints the same error
# metrics. For each scene, in one run: `impulse bench --quick --repeats 3 --scene S --json`
# then `v3bench S`, and the same again, so that each engine has two times and each pair of
# runs a ratio. See docs/bench/README.md.
#
#   scripts/bench-vs-v3.sh V3BENCH          # or V3BENCH=... scripts/bench-vs-v3.sh
#   IMPULSE=build/impulse (the default)     # the impulse binary to measure
#
# Needs jq. The Markdown goes to standard output, progress to standard error.
set -euo pipefail
cd "$(dirname "$0")/.."

v3bench="${1:-${V3BENCH:-}}"
impulse="${IMPULSE:-build/impulse}"
if [[ -z "$v3bench" ]]; then
  echo "bench-vs-v3.sh: give the path of Box2D v3's v3bench (argument or V3BENCH); it is built" >&2
  echo "  outside this project, by the Box2D v3 anchor's build script" >&2
  exit 2
fi
if [[ ! -x "$v3bench" ]]; then
  echo "bench-vs-v3.sh: v3bench not found or not executable: $v3bench (build it with the Box2D v3" >&2
  echo "  anchor's build script first)" >&2
  exit 2
fi
if [[ ! -x "$impulse" ]]; then
  echo "bench-vs-v3.sh: impulse not found: $impulse (build it, or set IMPULSE)" >&2
  exit 2
fi
command -v jq >/dev/null || { echo "bench-vs-v3.sh: needs jq (apt-get install jq)" >&2; exit 2; }

scenes=(pour-1000 pyramid-20 elastic-gas-100)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
for round in 1 2; do
  for s in "${scenes[@]}"; do
    echo "round $round: impulse bench $s" >&2
    "$impulse" bench --quick --repeats 3 --scene "$s" --json --out "$work/out-$round-$s" >"$work/impulse-$round-$s.json"
    echo "round $round: v3bench $s" >&2
    "$v3bench" "$s" >"$work/v3-$round-$s.jsonl"
  done
done
load_after="$(cut -d' ' -f1-3 /proc/loadavg)"

metric_of() {
  case "$1" in
    pour-1000) echo max_penetration ;;
    pyramid-20) echo max_drift ;;
    elastic-gas-100) echo energy_drift ;;
  esac
}
# impulse's default row and Box2D v3's default row (threshold -1: its default, 4 sub-steps).
impulse_default() { jq -c '.rows[] | select(.engine == "impulse" and .default)' "$work/impulse-$1-$2.json"; }
v3_default() { jq -c 'select(.threshold == -1 and .substeps == 4)' "$work/v3-$1-$2.jsonl"; }
num() { jq -r "$1" <<<"$2"; }
# A time in us to three figures or so, as the tables print it (2949, 40.8, 0.049).
jq_us='def us: if . >= 100 then (round | tostring) elif . >= 1 then ((. * 10 | round) / 10 | tostring)
              else ((. * 1000 | round) / 1000 | tostring) end;'

cpu="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)"
commit="$(git describe --always --dirty 2>/dev/null || echo unknown)"
echo "Measured $(date -u +%Y-%m-%d) by \`scripts/bench-vs-v3.sh\` on $(nproc) cores ($cpu), Debian $(cat /etc/debian_version 2>/dev/null || echo '?'),"
echo "impulse at commit $commit; load average $load_before before and $load_after after. Box2D v3 (commit 617d32ab, one"
echo "thread, sleeping off) was run by the anchor's own \`v3bench\`, not by impulse. Each engine's time is the better of"
echo "its two runs (the other in brackets); the ratios are per pair of runs made one right after the other."
echo
echo "| scene | error | impulse default | Box2D v3 default | impulse / v3 (run 1, run 2) | ratio of the better times | goal: <= 1x at equal or better error | cheapest impulse setting at equal or better error (run 1) |"
echo "|---|---|---|---|---|---|---|---|"
for s in "${scenes[@]}"; do
  m="$(metric_of "$s")"
  i1="$(impulse_default 1 "$s")"; i2="$(impulse_default 2 "$s")"
  v1="$(v3_default 1 "$s")"; v2="$(v3_default 2 "$s")"
  ti1="$(num .us_per_step "$i1")"; ti2="$(num .us_per_step "$i2")"
  tv1="$(num .us_per_step "$v1")"; tv2="$(num .us_per_step "$v2")"
  ei="$(num ".metrics.$m" "$i1")"; ev="$(num ".$m" "$v1")"
  stands_i="$(num '.metrics.stands | values' "$i1")"; stands_v="$(num '.stands | values' "$v1")"
  # The cheapest impulse point of the sweep whose error is at most v3's (and that stands).
  cheapest="$(jq -r --arg m "$m" --argjson ev "$ev" --argjson tv "$tv1" "$jq_us"'
      [.rows[] | select(.engine == "impulse" and .metrics[$m] <= $ev and .metrics.stands != false)]
      | sort_by(.us_per_step) | first
      | if . == null then "none" else "\(.label): \(.us_per_step | us) us, \(.us_per_step / $tv * 100 | round / 100)x" end' \
      "$work/impulse-1-$s.json")"
  awk -v s="$s" -v m="$m" -v ti1="$ti1" -v ti2="$ti2" -v tv1="$tv1" -v tv2="$tv2" -v ei="$ei" -v ev="$ev" \
      -v si="$stands_i" -v sv="$stands_v" -v cheapest="$cheapest" '
    function us(t) { return t >= 100 ? sprintf("%.0f us", t) : sprintf("%.1f us", t) }
    function minimum(a, b) { return a < b ? a : b }
    function maximum(a, b) { return a < b ? b : a }
    function stands(x) { return x == "" ? "" : (x == "true" || x == 1 ? ", stands" : ", falls") }
    BEGIN {
      bi = minimum(ti1, ti2); bv = minimum(tv1, tv2)
      best = bi / bv
      exact = (m == "energy_drift") ? (ei < 1e-9) : 1
      met = (best <= 1 && ei <= ev && exact && (si == "" || si == "true")) ? "yes" : "no"
      printf "| %s | %s | %s (%s), %.3g%s | %s (%s), %.4g%s | %.2f, %.2f | %.2f | %s | %s |\n", s, m,
        us(bi), us(maximum(ti1, ti2)), ei, stands(si), us(bv), us(maximum(tv1, tv2)), ev, stands(sv),
        ti1 / tv1, ti2 / tv2, best, met, cheapest
    }'
done

echo
echo "Where impulse's default step spends its time (\`impulse bench\`'s profile, from the run with impulse's better"
echo "time: each phase's mean per step and its share of the phases' sum, measured in a run of its own with the phase"
echo "clock on):"
echo
# The phases the first scene's profile has, in the order a step runs them (no joints here).
phases="$(impulse_default 1 "${scenes[0]}" | jq -r '[.profile.phases[].phase] | join(" ")')"
printf '| scene |'; for p in $phases; do printf ' %s |' "${p//_/ }"; done; echo ' sum | us/step (timed) |'
printf '|---|'; for p in $phases; do printf -- '---|'; done; echo '---|---|'
for s in "${scenes[@]}"; do
  r=1
  if awk -v a="$(num .us_per_step "$(impulse_default 2 "$s")")" -v b="$(num .us_per_step "$(impulse_default 1 "$s")")" \
      'BEGIN { exit !(a < b) }'; then r=2; fi
  impulse_default "$r" "$s" | jq -r --arg s "$s" --arg phases "$phases" "$jq_us"'
    . as $row
    | ($phases | split(" ")) as $names
    | [$row.profile.phases[] | {key: .phase, value: .}] | from_entries as $by
    | "| \($s) | " + ([$names[] | ($by[.] // {us_per_step: 0, share: 0}) | "\(.us_per_step | us) (\(.share * 100 | round)%)"] | join(" | "))
      + " | \($row.profile.sum_us_per_step | us) | \($row.us_per_step | us) |"'
done
