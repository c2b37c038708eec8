#!/usr/bin/env bash
# Makes the README's figures by running exactly the commands written under them: each block of
# commands after a "<!-- made by -->" line in README.md (tests/cli/doc_figures_test.cpp checks
# that every figure has one and that this script lists the same commands).
#
# Usage: scripts/make-doc-images.sh [--list]
#   --list  print the commands, one a line, and run nothing
#   PHONGLAB=path  the binary `phonglab` means (default build/release/src/phonglab)
# A `phonglab lab` line runs under a private Xvfb and its window is captured to the file its
# comment names; the `chromium` line needs build/web (make web) and is skipped without it.
set -euo pipefail
cd "$(dirname "$0")/.."

# The commands: the lines of each ```sh block that follows a "<!-- made by -->" line.
commands() {
  awk '/^<!-- made by -->$/ {marked = 1; next}
       marked {inside = $0 == "```sh"; marked = 0; next}
       inside && /^```$/ {inside = 0; next}
       inside && NF {print}' README.md
}

if [[ ${1:-} == --list ]]; then
  commands
  exit 0
fi
[[ $# -eq 0 ]] || { echo "make-doc-images: unknown argument $1 (only --list)" >&2; exit 2; }

P=${PHONGLAB:-build/release/src/phonglab}
[[ -x $P ]] || { echo "make-doc-images: $P is not an executable (build it first)" >&2; exit 2; }
ROOT=$PWD
phonglab() { "$ROOT/$P" "$@"; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"; [ -n "${XPID:-}" ] && kill "$XPID" 2>/dev/null; [ -n "${SERVER:-}" ] && kill "$SERVER" 2>/dev/null; true' EXIT

# `phonglab lab FLAGS   # ... captured: FILE`: the window under Xvfb, once it has drawn.
lab_window() {
  local line=$1 file flags
  file=${line##*captured: }
  flags=${line%%#*}
  flags=${flags#phonglab lab}
  if [[ -z ${XPID:-} ]]; then
    Xvfb :77 -screen 0 1920x1080x24 -nolisten tcp >/dev/null 2>&1 &
    XPID=$!
    sleep 1
  fi
  # shellcheck disable=SC2086  # the flags are words
  (cd "$WORK" && DISPLAY=:77 "$ROOT/$P" lab $flags >/dev/null 2>&1 &)
  local wid=""
  for _ in $(seq 50); do
    wid=$(DISPLAY=:77 xdotool search --onlyvisible --name '^phonglab' 2>/dev/null | head -1 || true)
    [[ -n $wid ]] && break
    sleep 0.1
  done
  [[ -n $wid ]] || { echo "make-doc-images: the lab's window never appeared" >&2; exit 1; }
  DISPLAY=:77 xdotool mousemove --window "$wid" 900 600
  sleep 1
  DISPLAY=:77 import -window "$wid" "$file"
  DISPLAY=:77 xdotool key --window "$wid" Escape
}

# The chromium line: build/web served on the port its URL names.
web_page() {
  local line=$1
  if [[ ! -f build/web/phonglab.wasm ]] || ! command -v chromium >/dev/null; then
    echo "make-doc-images: skipped (needs build/web and chromium): $line" >&2
    return
  fi
  (cd build/web && exec python3 -m http.server 8766 --bind 127.0.0.1 >/dev/null 2>&1) &
  SERVER=$!
  sleep 1
  local profile
  profile=$(mktemp -d)
  eval "${line%%#*} --user-data-dir=$profile --no-first-run --disable-background-networking" \
    ">/dev/null 2>&1"
  kill "$SERVER"
  SERVER=""
  rm -rf "$profile"
}

while IFS= read -r line; do
  echo "+ $line"
  case $line in
    "phonglab lab "*) lab_window "$line" ;;
    "chromium "*) web_page "$line" ;;
    phonglab\ *) eval "$line" >/dev/null ;;
    *) echo "make-doc-images: not a command this script runs: $line" >&2; exit 2 ;;
  esac
done < <(commands)
