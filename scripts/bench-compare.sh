#!/usr/bin/env bash
# Two phonglab builds' `bench` figures, interleaved in one run so the shared machine's noise
# falls on both alike: ROUNDS rounds of A then B, then the median of each build's medians and
# B/A. Usage: bench-compare.sh A_BINARY B_BINARY [ROUNDS] [bench flags...]
# Build A from an older commit in a worktree, for example:
#   git worktree add /tmp/before <commit> && (cd /tmp/before && cmake --preset release &&
#   cmake --build build/release --target phonglab)
set -euo pipefail
A=$1
B=$2
ROUNDS=${3:-5}
shift $(( $# >= 3 ? 3 : $# ))
FLAGS=("$@")
[ ${#FLAGS[@]} -gt 0 ] || FLAGS=(--frames 300)

field() { sed -n "s/.*\"$1\": *\([0-9.eE+-]*\).*/\1/p"; }
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

declare -A R
for i in $(seq "$ROUNDS"); do
  for name in A B; do
    bin=${!name}
    json=$("$bin" bench --json "${FLAGS[@]}")
    R[$name,render]+="$(echo "$json" | field render_ms_median) "
    R[$name,readback]+="$(echo "$json" | field readback_ms_median) "
  done
done

echo "bench ${FLAGS[*]}, $ROUNDS rounds interleaved (median of per-round medians, ms)"
printf '%-10s %10s %10s %8s\n' figure A B B/A
for f in render readback; do
  a=$(echo "${R[A,$f]}" | tr ' ' '\n' | grep . | median)
  b=$(echo "${R[B,$f]}" | tr ' ' '\n' | grep . | median)
  printf '%-10s %10.3f %10.3f %8.3f\n' "$f" "$a" "$b" "$(awk "BEGIN {print $b / $a}")"
done
