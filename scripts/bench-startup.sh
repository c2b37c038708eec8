#!/usr/bin/env bash
# Process start to PNG on disk: `phonglab render` (default scene, 800x600) against the minimal
# EGL program (bench/minimal_egl_png.cpp), interleaved, and the ratio of their medians.
#
# Usage: scripts/bench-startup.sh [--check] [PHONGLAB] [MINIMAL] [N]
#   PHONGLAB  default build/release/src/phonglab
#   MINIMAL   default build/release/bench/minimal_egl_png
#   N         runs of each, default 30, after one warm-up run of each
#   --check   exit 1 when phonglab's median is more than 1.10x the minimal program's
set -euo pipefail

check=0
args=()
for a in "$@"; do
  case $a in
    --check) check=1 ;;
    -h | --help) sed -n '2,10s/^# \{0,1\}//p' "$0"; exit 0 ;;
    *) args+=("$a") ;;
  esac
done
P=${args[0]:-build/release/src/phonglab}
M=${args[1]:-build/release/bench/minimal_egl_png}
N=${args[2]:-30}
LIMIT=1.10
for b in "$P" "$M"; do
  [[ -x $b ]] || { echo "bench-startup: $b is not an executable (build it first)" >&2; exit 2; }
done
[[ $N =~ ^[1-9][0-9]*$ ]] || { echo "bench-startup: N must be a positive count, not $N" >&2; exit 2; }

OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

# Bash's own clock ($EPOCHREALTIME, microseconds) costs no fork, unlike `date`: only the process
# under test is between the two readings. The PNG is removed first and must exist afterwards, so
# a run that exits without writing it fails the benchmark rather than looking fast.
run_once() {  # run_once NAME -> prints "wall_microseconds cpu_milliseconds"
  local png="$OUT/$1.png" s e c0
  rm -f "$png"
  children_cpu_ms
  c0=$cpu_ms
  if [[ $1 == phonglab ]]; then
    s=$EPOCHREALTIME
    "$P" render -o "$png" >/dev/null
    e=$EPOCHREALTIME
  else
    s=$EPOCHREALTIME
    "$M" "$png"
    e=$EPOCHREALTIME
  fi
  children_cpu_ms
  [[ -s $png ]] || { echo "bench-startup: $1 exited without writing $png" >&2; exit 1; }
  echo "$(( ${e/./} - ${s/./} )) $(( cpu_ms - c0 ))"
}

# Sets cpu_ms: the CPU time (user + system, all threads) of this shell's finished children, from
# `times`, in ms. It counts what the process did, not what it waited for: a second opinion when
# the machine is not quiet. (`times` must run in this shell, not in a $(...) of its own, which
# has no children: hence a variable and a file rather than output.)
children_cpu_ms() {
  local u sy
  times >"$OUT/cpu"
  { read -r _; read -r u sy; } <"$OUT/cpu"
  cpu_ms=$(( $(to_ms "$u") + $(to_ms "$sy") ))
}
to_ms() {  # 1m2.345s -> 62345
  local m=${1%%m*} sec=${1#*m}
  sec=${sec%s}
  echo $(( 10#$m * 60000 + 10#${sec%.*} * 1000 + 10#${sec#*.} ))
}

# Both programs are mostly single-threaded CPU work on llvmpipe: anything else running on the
# machine slows them unevenly, so the load is printed beside the figures.
load_before=$(cut -d' ' -f1 /proc/loadavg)

# One warm-up each: the page cache and Mesa's shader disk cache, as a user's second run has them.
run_once phonglab >/dev/null
run_once minimal >/dev/null
# A B A B ...: drift in the machine's load lands on both alike.
# (Each time is assigned before it is printed: a failed run then stops the script under set -e.)
for ((i = 0; i < N; ++i)); do
  t=$(run_once phonglab); echo "phonglab $t"
  t=$(run_once minimal); echo "minimal $t"
done >"$OUT/times"

stats() {  # stats NAME COLUMN -> "median p95 min" of that column
  awk -v n="$1" -v c="$2" '$1 == n {print $c}' "$OUT/times" | sort -n |
    awk '{a[NR] = $1} END {
      p = int(NR * 0.95 + 0.999999); if (p < 1) p = 1; if (p > NR) p = NR
      m = NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2
      print m, a[p], a[1]}'
}
read -r pm pp pn <<<"$(stats phonglab 2)"
read -r mm mp mn <<<"$(stats minimal 2)"
read -r pc _ _ <<<"$(stats phonglab 3)"
read -r mc _ _ <<<"$(stats minimal 3)"
awk -v n="$N" -v pm="$pm" -v pp="$pp" -v pn="$pn" -v mm="$mm" -v mp="$mp" -v mn="$mn" \
    -v pc="$pc" -v mc="$mc" 'BEGIN {
  printf "process start to PNG on disk, 800x600, %d runs each, interleaved\n", n
  printf "  phonglab render: median %7.1f ms  p95 %7.1f ms  min %7.1f ms  (CPU median %5.0f ms)\n",
         pm / 1e3, pp / 1e3, pn / 1e3, pc
  printf "  minimal_egl_png: median %7.1f ms  p95 %7.1f ms  min %7.1f ms  (CPU median %5.0f ms)\n",
         mm / 1e3, mp / 1e3, mn / 1e3, mc
  printf "  ratio of medians (phonglab / minimal): %.3f  (CPU time: %.3f)\n", pm / mm, pc / mc
}'
echo "  load average (1 min) before $load_before, after $(cut -d' ' -f1 /proc/loadavg)"
if ((check)) && awk -v pm="$pm" -v mm="$mm" -v l="$LIMIT" 'BEGIN {exit !(pm / mm > l)}'; then
  echo "bench-startup: phonglab render is over ${LIMIT}x the minimal program" >&2
  exit 1
fi
