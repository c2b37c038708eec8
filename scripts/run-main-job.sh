#!/usr/bin/env bash
# The main job of `make run`: the lab where there is a display, else a render of the default scene.
set -euo pipefail
PHONGLAB="$1"
OUT="phonglab.png"

render() {
  "$PHONGLAB" render -o "$OUT"
}

if [ ! -x "$(dirname "$PHONGLAB")/../src/phonglab" ] && [ ! -x "$PHONGLAB" ]; then
  echo "run-main-job: $PHONGLAB was not built" >&2
  exit 1
fi

if "$PHONGLAB" lab --help >/dev/null 2>&1; then
  if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    # The lab exits 1 when it cannot make its window; fall back to the headless render then.
    if "$PHONGLAB" lab; then exit 0; fi
    status=$?
    if [ "$status" -ne 1 ]; then exit "$status"; fi
    echo "phonglab: the lab window could not be opened; rendering the default scene to $OUT instead"
  else
    echo "phonglab: no display (DISPLAY and WAYLAND_DISPLAY are unset); rendering the default scene to $OUT instead"
  fi
fi
render
