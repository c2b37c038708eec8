#!/usr/bin/env bash
# Regenerates the pictures in docs/images: the lab window (under Xvfb) and phong vs gouraud.
set -euo pipefail
cd "$(dirname "$0")/.."
P=build/release/src/phonglab
OUT=docs/images
mkdir -p "$OUT"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"; [ -n "${XPID:-}" ] && kill "$XPID" 2>/dev/null || true' EXIT

Xvfb :77 -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
XPID=$!
sleep 1
(cd "$WORK" && DISPLAY=:77 "$OLDPWD/$P" lab --size 1024x640 >/dev/null 2>&1 &)
for _ in $(seq 50); do
  WID=$(DISPLAY=:77 xdotool search --onlyvisible --name '^phonglab' 2>/dev/null | head -1 || true)
  [ -n "$WID" ] && break
  sleep 0.1
done
DISPLAY=:77 xdotool mousemove --window "$WID" 900 600
sleep 0.5
DISPLAY=:77 import -window "$WID" "$OUT/lab.png"
DISPLAY=:77 xdotool key Escape

F="--size 480x360 --camera 0.4,0.9,3 --target 0,0,0 --light-pos 0.2,0.5,1.3 --shininess 16"
$P render -o "$WORK/phong.png" $F >/dev/null
$P render -o "$WORK/gouraud.png" $F --shading gouraud >/dev/null
convert "$WORK/phong.png" "$WORK/gouraud.png" +append "$OUT/phong-vs-gouraud.png"
S="--size 400x300 --mesh sphere --scale 0.6,1.4,1.6 --rotate 30,1,1,0 --camera 1.5,0.9,1.6 --target 0,0,0 --light-pos 0.3,0.7,1.1 --no-light-cube"
$P render -o "$WORK/nm-on.png" $S >/dev/null
$P render -o "$WORK/nm-off.png" $S --normal-matrix off >/dev/null
convert "$WORK/nm-on.png" "$WORK/nm-off.png" +append "$OUT/normal-matrix.png"
$P render -o "$OUT/default.png" >/dev/null

# The term views of the default scene, in kTermViews' order, four to a row.
V="--size 240x180"
for v in lit ambient diffuse specular n-dot-l spec-base normals clip; do
  $P render -o "$WORK/view-$v.png" $V --view "$v" >/dev/null
done
convert "$WORK"/view-{lit,ambient,diffuse,specular}.png +append "$WORK/views-1.png"
convert "$WORK"/view-{n-dot-l,spec-base,normals,clip}.png +append "$WORK/views-2.png"
convert "$WORK/views-1.png" "$WORK/views-2.png" -append "$OUT/views.png"

# Each classic mistake: right | mistake | difference, on the scaled sphere beside the cube light.
M="--size 200x150 --mesh sphere --scale 0.6,1.4,1.6 --rotate 30,1,1,0 --camera 1.5,0.9,1.6 --target 0,0,0 --light-pos 0.3,0.7,1.1 --shininess 8 --no-light-cube"
for m in no-normal-matrix reversed-light mixed-spaces no-clamp unnormalized reflect-sign view-reversed view-pos-origin; do
  $P render -o "$OUT/mistake-$m.png" $M --compare-mistake "$m" >/dev/null
done
# One model's normals: file, flat, smooth (crease 60), smooth (crease 180).
N="--mesh docs/models/cylinder.obj --size 240x240 --camera 0.9,1.0,1.4 --target 0,-0.05,0 --light-pos -1.2,1.2,1.4 --no-light-cube --shininess 64"
$P render -o "$WORK/n-file.png" $N --normals file >/dev/null
$P render -o "$WORK/n-flat.png" $N --normals flat >/dev/null
$P render -o "$WORK/n-smooth.png" $N --normals smooth >/dev/null
$P render -o "$WORK/n-crease.png" $N --normals smooth --crease 180 >/dev/null
convert "$WORK"/n-{file,flat,smooth,crease}.png +append "$OUT/normals.png"

# Exercise 4's curve on the sphere of the normal-matrix figure.
$P tessellation --shape sphere --from 3 --to 128 -o "$OUT/gouraud-curve.png" \
  --size 400x300 --camera 1.5,0.9,1.6 --target 0,0,0 --light-pos 0.3,0.7,1.1 >/dev/null

# A thousand copies of the cube: --grid.
$P render -o "$OUT/grid.png" --size 800x450 --grid 10,10,10 --camera 16,11,28 --target 0,-1,0 \
  --light-pos 12,20,25 >/dev/null

# Exercise 2 as a contact sheet, exercise 1 as a film.
$P sweep --param shininess=2,4,8,16,32,64,128,256 --param specular=0.5,1 --cell 160x120 \
  --camera -0.9,0.8,2.4 --target 0,0,0 --light-pos 0.6,0.4,1.6 --no-light-cube \
  -o "$OUT/exercise2-sheet.png" >/dev/null
$P animate -o "$OUT/exercise1.gif" --size 360x240 --frames 60 --fps 15 --light-path on \
  --camera 1,1.8,4.5 --target 1,0,0 --fov 60 >/dev/null

# docs/CUSTOM_LIGHTING.md's examples beside the chapter's model.
C="--param shading=phong,custom --mesh sphere:64 --cell 240x180 --camera 0,0.4,2.6 --target 0,0,0 --light-pos 1.2,1,2"
$P sweep $C --custom docs/custom/toon.glsl -o "$WORK/toon.png" >/dev/null
$P sweep $C --custom docs/custom/oren_nayar.glsl -o "$WORK/oren-nayar.png" >/dev/null
convert "$WORK/toon.png" "$WORK/oren-nayar.png" -append "$OUT/custom-lighting.png"

echo "wrote $OUT/exercise2-sheet.png $OUT/exercise1.gif $OUT/custom-lighting.png"
echo "wrote $OUT/normals.png $OUT/gouraud-curve.png $OUT/grid.png"
echo "wrote $OUT/lab.png $OUT/phong-vs-gouraud.png $OUT/normal-matrix.png $OUT/default.png $OUT/views.png $OUT/mistake-*.png"

# The web page (README, "The lab in a web page"): the default scene in headless Chromium.
if [[ -f build/web/phonglab.wasm ]] && command -v chromium >/dev/null; then
  (cd build/web && exec python3 -m http.server 8766 --bind 127.0.0.1 >/dev/null 2>&1) &
  SERVER=$!
  sleep 1
  PROFILE=$(mktemp -d)
  chromium --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
    --no-first-run --disable-background-networking --disable-component-update --disable-sync \
    --hide-scrollbars --user-data-dir="$PROFILE" --window-size=1240,600 --timeout=6000 \
    --screenshot="$PWD/docs/images/web.png" "http://127.0.0.1:8766/index.html?size=800x600" \
    >/dev/null 2>&1
  kill "$SERVER"
  rm -rf "$PROFILE"
fi
