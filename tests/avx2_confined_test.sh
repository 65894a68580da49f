#!/usr/bin/env bash
# The AVX2 and AVX-512 code of the wide contact solver (src/physics/contact_solver_wide.cpp: its
# kernels compiled once for each in a pragma region, each called only where the CPU has it) must
# stay in its own kernels: an inline function of a header compiled there for AVX and shared out of
# line with the rest of the program would crash a CPU without it anywhere it is called. Lists
# every function of the binary that holds a VEX- or EVEX-encoded (AVX, AVX-512) instruction on
# xmm or ymm registers and fails unless each is a wide kernel (a function taking WideBlock).
# Exits 77 (skipped) without objdump.
#   tests/avx2_confined_test.sh BINARY
set -euo pipefail
binary="$1"
command -v objdump >/dev/null || { echo "avx2 test: objdump not installed, skipped"; exit 77; }
command -v c++filt >/dev/null || { echo "avx2 test: c++filt not installed, skipped"; exit 77; }
# A VEX instruction's mnemonic starts with v and names an SSE/AVX operation on xmm or ymm.
functions="$(objdump -d --no-show-raw-insn "$binary" |
  awk '/^[0-9a-f]+ <.*>:$/ { fn = $2 } /\tv[a-z0-9]+ .*%[xy]mm/ { print fn }' | sort -u | c++filt)"
[[ -n "$functions" ]] || { echo "avx2 test: FAIL: no AVX code at all in $binary (is the wide solver built?)" >&2; exit 1; }
stray="$(grep -v 'WideBlock' <<<"$functions" || true)"
if [[ -n "$stray" ]]; then
  echo "avx2 test: FAIL: AVX instructions outside the wide contact solver's kernels:" >&2
  echo "$stray" >&2
  exit 1
fi
echo "avx2 test: AVX code only in the wide kernels:"
echo "$functions"
