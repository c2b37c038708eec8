#!/usr/bin/env bash
# The main job of `make run`: the lab where there is a display, else a render of the default scene.
set -uo pipefail
PHONGLAB="$1"
OUT="phonglab.png"

if [ ! -x "$PHONGLAB" ]; then
  echo "run-main-job: $PHONGLAB was not built" >&2
  exit 1
fi

if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  "$PHONGLAB" lab
  status=$?
  # 1 means the window could not be made (the lab has said why); anything else is the lab's own.
  if [ "$status" -ne 1 ]; then exit "$status"; fi
  echo "phonglab: the lab window could not be opened; rendering the default scene to $OUT instead"
else
  echo "phonglab: no display (DISPLAY and WAYLAND_DISPLAY are unset); rendering the default scene to $OUT instead"
fi
exec "$PHONGLAB" render -o "$OUT"
