#!/usr/bin/env bash
# Frame time of the lab in a web page (headless Chromium, WebGL2 on SwiftShader) beside the
# desktop lab (GLFW under a private Xvfb, llvmpipe), same scene and size, in one run.
#
# Usage: scripts/bench-web.sh [BUILD] [FRAMES] [SIZE]
#   BUILD   default build/release (phonglab and bench/web_frame_time); the page is build/web
#   FRAMES  default 200
#   SIZE    default 800x600
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,9s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
B=${1:-build/release}
N=${2:-200}
SIZE=${3:-800x600}
[[ -x $B/bench/web_frame_time && -f build/web/phonglab.wasm ]] ||
  { echo "bench-web: build first (make build web)" >&2; exit 2; }
for shading in phong gouraud; do
  "$B/bench/web_frame_time" build/web "size=$SIZE&shading=$shading&hide-panel=1" "$N" |
    sed "s/^/$shading: /"
  xvfb-run -a -s "-screen 0 1600x900x24" "$B/src/phonglab" lab --hide-panel --size "$SIZE" \
    --shading "$shading" --frames "$N" 2>/dev/null | sed "s/^/$shading: desktop lab /"
done
