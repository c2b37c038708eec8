#!/usr/bin/env bash
# The main job of `make run`: the lab where there is a display, else a render of the default scene.
set -uo pipefail
PHONGLAB="$1"
OUT="phonglab.png"

if [ ! -x "$PHONGLAB" ]; then
  echo "run-main-job: $PHONGLAB was not built" >&2
  exit 1
fi

fallback() {
  echo "phonglab: $1; rendering the default scene to $OUT instead"
  exec "$PHONGLAB" render -o "$OUT"
}

if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  fallback "no display (DISPLAY and WAYLAND_DISPLAY are unset)"
fi

errors=$(mktemp)
trap 'rm -f "$errors"' EXIT
"$PHONGLAB" lab 2>"$errors"
status=$?
# Only a window that could not be made falls back, in one line; any other failure is the lab's.
if [ "$status" -eq 1 ] && grep -q "cannot open" "$errors"; then
  reason=$(grep -o "cannot open[^;]*" "$errors" | head -1)
  rm -f "$errors"  # fallback execs: the EXIT trap would not run
  fallback "the lab $reason"
fi
cat "$errors" >&2
exit "$status"
