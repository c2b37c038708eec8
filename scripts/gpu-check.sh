#!/usr/bin/env bash
# On a machine with an NVIDIA GPU: the GL tests and the bench table on the GPU, then a summary
# (the Markdown for docs/PERFORMANCE.md's GPU section). Under 8 minutes once built; it builds
# (make build) first when the build folder has no tests.
# Usage: scripts/gpu-check.sh [BUILD_DIR]     (default build/release)
set -uo pipefail
build=${1:-build/release}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
start=$(date +%s)
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT

echo "== GPU"
if command -v nvidia-smi > /dev/null; then
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
else
  echo "nvidia-smi not found: this is not an NVIDIA machine (the results below are the CPU's)"
fi

if [ ! -x "$build/tests/gl_tests" ] || [ ! -x "$build/src/phonglab" ]; then
  echo "== build ($build)"
  make build PRESET="$(basename "$build")" JOBS="$(nproc)" > "$log/build.txt" 2>&1 \
    || { tail -30 "$log/build.txt"; echo "gpu-check: the build failed"; exit 1; }
fi
P="$build/src/phonglab"

echo "== GL driver"
renderer=$("$P" bench --frames 1 --size 8x8 | sed -n 's/^renderer: //p')
echo "$renderer"
case "$renderer" in
  *llvmpipe*|*softpipe*) echo "warning: EGL gave a software renderer, not the GPU" ;;
esac

echo "== gl tests"
timeout 300 ctest --test-dir "$build" -L gl -j "$(nproc)" --timeout 120 --output-on-failure \
  > "$log/gl.txt" 2>&1
gl_status=$?
grep -E "tests passed|tests failed|The following tests FAILED" -A20 "$log/gl.txt" | head -30

echo "== bench (1920x1080, median of 30 frames after 10)"
field() { sed -n "s/.*\"$1\": *\([0-9.e+-]*\).*/\1/p" "$log/b.json" | head -1; }
row() {  # LABEL FLAGS...: instanced and naive medians and their ratio
  local label=$1 i n
  shift
  timeout 120 "$P" bench --json --frames 30 --size 1920x1080 "$@" > "$log/b.json" || return
  i=$(field render_ms_median)
  timeout 120 "$P" bench --json --frames 30 --size 1920x1080 --render-path naive "$@" \
    > "$log/b.json" || return
  n=$(field render_ms_median)
  printf '| %s | %.3f | %.3f | %.2f |\n' "$label" "$i" "$n" "$(awk "BEGIN { print $i / $n }")"
}
{
  echo "GPU: $renderer"
  echo
  echo "| scene | instanced (ms) | naive (ms) | instanced / naive |"
  echo "|---|---:|---:|---:|"
  row "the chapter's cube" --camera 1.2,1,2.8
  row "1,000 cubes" --grid 10,10,10 --camera 12,10,31 --target 0,0,0
  row "10,000 cubes" --grid 25,20,20 --camera 30,25,73 --target 0,0,0
  row "100,000 cubes" --grid 50,50,40 --camera 60,50,143 --target 0,0,0 --far 410
  row "100,000 cubes, inside" --grid 50,50,40 --camera 1,0.3,8 --target 0.5,-0.5,-20 --far 200
  row "sphere:2000 (4 M triangles)" --mesh sphere:2000 --camera 0,0,2.6 --target 0,0,0
} | tee "$log/table.md"

echo "== summary"
echo "gl tests: $([ "$gl_status" = 0 ] && echo passed || echo FAILED)"
echo "elapsed: $(( $(date +%s) - start )) s"
exit "$gl_status"
