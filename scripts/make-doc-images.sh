#!/usr/bin/env bash
# Makes the docs' figures by running exactly the commands written under them: each block of
# commands after a "<!-- made by -->" line in README.md, then in docs/**.md in the order of their
# paths (tests/cli/doc_figures_test.cpp checks that every figure has one and that this script
# lists the same commands, in the same order). The commands run from the project's folder.
#
# Usage: scripts/make-doc-images.sh [--list] [--benchmarks]
#   --list        print the commands, one a line, and run nothing
#   --benchmarks  also run the benchmark scripts whose figures are measurements (minutes each);
#                 without it they are named and skipped
#   PHONGLAB=path  the binary `phonglab` means (default build/release/src/phonglab)
# A `phonglab lab` line runs under a private Xvfb and its window is captured to the file its
# comment names; the `chromium` line needs build/web (make web) and is skipped without it.
set -euo pipefail
cd "$(dirname "$0")/.."

# The Markdown files, in the docs' tests' order (tests/support/doc_files.h): README.md, then
# docs/**.md sorted by path, byte by byte.
markdown_files() {
  echo README.md
  find docs -name '*.md' -type f | LC_ALL=C sort
}

# The commands: the lines of each ```sh block that follows a "<!-- made by -->" line.
commands() {
  local file
  while IFS= read -r file; do
    awk '/^<!-- made by -->$/ {marked = 1; next}
         marked {inside = $0 == "```sh"; marked = 0; next}
         inside && /^```$/ {inside = 0; next}
         inside && NF {print}' "$file"
  done < <(markdown_files)
}

benchmarks=0
for arg in "$@"; do
  case $arg in
    --list) commands; exit 0 ;;
    --benchmarks) benchmarks=1 ;;
    *) echo "make-doc-images: unknown argument $arg (--list or --benchmarks)" >&2; exit 2 ;;
  esac
done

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
    scripts/bench-*)
      if [[ $benchmarks == 1 ]]; then
        eval "${line%%#*}"
      else
        echo "make-doc-images: skipped (a measurement; --benchmarks runs it): $line" >&2
      fi
      ;;
    *) echo "make-doc-images: not a command this script runs: $line" >&2; exit 2 ;;
  esac
done < <(commands)
