#!/usr/bin/env bash
# The lab panel's cost a frame: `phonglab lab --frames N` in one 1920x1080 window under its own
# Xvfb, the panel shown (a 1560x1080 view beside it: the view alone shown while the panel stands,
# the default; the whole window swapped with the panel's picture copied in, --full-swap; drawn
# every frame, --no-panel-cache) and hidden (the view the whole window),
# against a window that only clears and swaps (bench/clear_swap_window.cpp), interleaved round
# by round; the medians of the rounds' medians, and the panel's cost as shown minus hidden.
#
# Usage: scripts/bench-panel.sh [PHONGLAB] [BASELINE] [ROUNDS] [FRAMES]
#   PHONGLAB  default build/release/src/phonglab
#   BASELINE  default build/release/bench/clear_swap_window
#   ROUNDS    default 7; FRAMES per run, default 300 (the first is not counted)
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,9s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
P=${1:-build/release/src/phonglab}
B=${2:-build/release/bench/clear_swap_window}
ROUNDS=${3:-7}
FRAMES=${4:-300}
for b in "$P" "$B"; do
  [[ -x $b ]] || { echo "bench-panel: $b is not an executable (build it first)" >&2; exit 2; }
done
for n in "$ROUNDS" "$FRAMES"; do
  [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "bench-panel: $n is not a positive count" >&2; exit 2; }
done
command -v Xvfb >/dev/null || { echo "bench-panel: Xvfb is not installed" >&2; exit 2; }

DISPLAY_NUMBER=93
Xvfb ":$DISPLAY_NUMBER" -screen 0 1920x1080x24 -nolisten tcp >/dev/null 2>&1 &
XPID=$!
WORK=$(mktemp -d)
trap 'kill "$XPID" 2>/dev/null || true; rm -rf "$WORK"' EXIT
sleep 1
export DISPLAY=":$DISPLAY_NUMBER"

median() { sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
# One run's median frame time (ms): the lab from a folder of its own (it writes nothing there).
lab() { (cd "$WORK" && "$OLDPWD/$P" lab --frames "$FRAMES" "$@") | awk '/^frames/ {print $4}'; }

# A build from before the panel's picture (to compare with) has no --no-panel-cache: that row
# is then the same as the shown one.
nocache=--no-panel-cache
"$P" lab --help | grep -q -- --no-panel-cache || nocache=
fullswap=--full-swap
"$P" lab --help | grep -q -- --full-swap || fullswap=
for r in $(seq "$ROUNDS"); do
  lab --size 1560x1080 $nocache >>"$WORK/uncached"
  lab --size 1560x1080 $fullswap >>"$WORK/whole"
  lab --size 1560x1080 >>"$WORK/shown"
  lab --size 1920x1080 --hide-panel >>"$WORK/hidden"
  "$B" 1920 1080 "$FRAMES" | awk '{print $4}' >>"$WORK/floor"
  echo "round $r: drawn every frame $(tail -1 "$WORK/uncached") ms, its picture copied $(tail -1 "$WORK/whole") ms, shown $(tail -1 "$WORK/shown") ms, hidden $(tail -1 "$WORK/hidden") ms, clear-and-swap $(tail -1 "$WORK/floor") ms" >&2
done
uncached=$(median <"$WORK/uncached")
whole=$(median <"$WORK/whole")
shown=$(median <"$WORK/shown")
hidden=$(median <"$WORK/hidden")
floor=$(median <"$WORK/floor")
echo "1920x1080, $ROUNDS rounds of $FRAMES frames, medians of the rounds' medians:"
echo "  panel drawn every frame (--no-panel-cache)  $uncached ms"
echo "  its picture copied every frame (--full-swap) $whole ms"
echo "  panel shown (the view alone while it stands) $shown ms"
echo "  panel hidden                               $hidden ms"
echo "  a window that clears and swaps             $floor ms"
awk -v u="$uncached" -v w="$whole" -v s="$shown" -v h="$hidden" -v f="$floor" 'BEGIN {
  printf "  the panel costs (shown - hidden): %.2f ms, %.2f ms copied every frame, %.2f ms drawn every frame\n", s - h, w - h, u - h
  printf "  shown/hidden %.2fx; hidden/clear-and-swap %.2fx\n", s / h, h / f }'
