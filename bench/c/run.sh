#!/usr/bin/env bash
# bench/c/run.sh BENCH_BINARY GOLDEN_HEX OUT_DIR   (run by `make bench-c`)
#
# Counts the instructions of one decode, in the generated codec and in the hand-written
# one, with valgrind --tool=callgrind (collection toggled on only inside
# callgrind_decode_ours / callgrind_decode_hw of bench/c/bench.c, divided by the decodes
# they run), then runs the timed benchmark. Its stdout is the benchmark's ONE JSON line;
# everything else goes to stderr. Without valgrind the two instruction counts are left out.
set -euo pipefail
bin="$1" golden="$2" out="$3"
mkdir -p "$out"

per_decode() {
  local which="$1" file="$out/callgrind.$1.out" decodes total
  decodes="$(valgrind --tool=callgrind --callgrind-out-file="$file" --toggle-collect="callgrind_decode_$which" \
    "$bin" "$golden" --callgrind "$which" 2> "$out/callgrind.$which.log")"
  total="$(awk '$1 == "totals:" { print $2; exit }' "$file")"
  [ -n "$total" ] && [ "$decodes" -gt 0 ] || { echo "bench/c/run.sh: no callgrind totals in $file" >&2; exit 1; }
  awk -v t="$total" -v n="$decodes" 'BEGIN { printf "%.1f", t / n }'
}

if command -v valgrind > /dev/null; then
  ours="$(per_decode ours)"
  hw="$(per_decode hw)"
  echo "bench-c: callgrind: $ours instructions per decode (generated), $hw (hand-written)" >&2
  exec "$bin" "$golden" --instructions "$ours" "$hw"
fi
echo "bench-c: valgrind not found: no instruction counts" >&2
exec "$bin" "$golden"
