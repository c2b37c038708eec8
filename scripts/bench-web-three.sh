#!/usr/bin/env bash
# phonglab's web page beside three.js on the same scene (the chapter's cube and light cube,
# 800x600, seen from (0, 0, 3)) in one headless Chromium (WebGL2 on SwiftShader): five
# interleaved pairs of 200 timed frames a page, for phong (three.js's MeshPhongMaterial) and
# gouraud (its MeshLambertMaterial), then each page's start (navigation to its first frame).
# three.js is fetched from the npm registry into the build folder (never committed or shipped).
#
# Usage: scripts/bench-web-three.sh [BUILD] [FRAMES] [PAIRS]
#   BUILD   default build/release (bench/web_vs_three); the page is build/web (make web)
#   FRAMES  default 200
#   PAIRS   default 5
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,11s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
B=${1:-build/release}
N=${2:-200}
P=${3:-5}
THREE=0.170.0  # r170
[[ -x $B/bench/web_vs_three && -f build/web/phonglab.wasm ]] ||
  { echo "bench-web-three: build first (make build web)" >&2; exit 2; }
peer=$B/bench-three/three-$THREE
if [[ ! -f $peer/package/build/three.module.js ]]; then
  command -v curl > /dev/null || { echo "bench-web-three: needs curl to fetch three.js" >&2; exit 2; }
  mkdir -p "$peer"
  curl -fsSL "https://registry.npmjs.org/three/-/three-$THREE.tgz" -o "$peer.tgz.part"
  mv "$peer.tgz.part" "$peer.tgz"
  tar -xzf "$peer.tgz" -C "$peer" package/build package/package.json
fi
# One site for both pages, so that both are served alike.
site=$B/bench-three/site
rm -rf "$site"
mkdir -p "$site"
cp build/web/* "$site/"
cp bench/web/three.html "$peer"/package/build/*.js "$site/"
"$B/bench/web_vs_three" "$site" "$N" "$P" "${4:-800x600}" ${SKIP_START:+--no-start}
