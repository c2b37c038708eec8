#!/usr/bin/env bash
# Process start to PNG on disk for `phonglab render` (default scene, 800x600), N runs.
set -euo pipefail
P=${1:-build/release/src/phonglab}
N=${2:-30}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
"$P" render -o "$OUT/warm.png" >/dev/null  # warms the page cache and Mesa's shader cache
for i in $(seq "$N"); do
  s=$(date +%s%N)
  "$P" render -o "$OUT/t.png" >/dev/null
  e=$(date +%s%N)
  echo $(( (e - s) / 1000 ))
done | sort -n | awk '{a[NR]=$1} END {printf "time to PNG over %d runs: median %.1f ms, p95 %.1f ms, min %.1f ms\n", NR, a[int((NR+1)/2)]/1000, a[int(NR*0.95)]/1000, a[1]/1000}'
