#!/usr/bin/env bash
# Frame time against object count, pixel count and triangle count, for the instanced and the
# naive render path, measured in one run: prints Markdown tables, writes the CSV and the chart
# (docs/images/scaling.png), and with --update-docs puts the tables into docs/PERFORMANCE.md
# between its "scaling" markers.
# Usage: scripts/bench-scaling.sh [--update-docs] [--frames N] [BUILD_DIR]
set -euo pipefail
update=0
frames=10
build=build/release
while [ $# -gt 0 ]; do
  case "$1" in
    --update-docs) update=1 ;;
    --frames) frames="$2"; shift ;;
    *) build="$1" ;;
  esac
  shift
done
P="$build/src/phonglab"
CHART="$build/bench/scaling_chart"
for f in "$P" "$CHART"; do
  [ -x "$f" ] || { echo "bench-scaling: $f is not built (make build)" >&2; exit 2; }
done
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
csv="$out/scaling.csv"
: > "$csv"

field() { sed -n "s/.*\"$1\": *\([0-9.e+-]*\).*/\1/p" "$2" | head -1; }

# bench SWEEP SERIES X FLAGS...: one median frame time (render, glFinish) into the CSV.
bench() {
  local sweep=$1 series=$2 x=$3
  shift 3
  "$P" bench --json --frames "$frames" "$@" > "$out/last.json"
  local ms
  ms=$(field render_ms_median "$out/last.json")
  echo "$sweep,$series,$x,$ms" >> "$csv"
  printf '%s\n' "$sweep $series $x: $ms ms (hidden $(field occluded "$out/last.json"), outside $(field culled "$out/last.json"), rss $(field peak_rss_mib "$out/last.json") MiB)" >&2
}

# A grid of NX,NY,NZ cubes 2 apart, seen whole from outside (the camera scaled with it).
grid_view() {
  local nx=$1 ny=$2 nz=$3
  local r=$(( nx > ny ? (nx > nz ? nx : nz) : (ny > nz ? ny : nz) ))
  echo "--grid $nx,$ny,$nz --camera $(( r * 12 / 10 )),$r,$(( r * 28 / 10 + 3 )) --target 0,0,0 --far $(( r * 8 + 10 ))"
}

echo "objects" >&2
for g in 1,1,1 5,2,1 5,5,4 10,10,10 25,20,20 50,50,40; do
  IFS=, read -r nx ny nz <<< "$g"
  n=$(( nx * ny * nz ))
  for path in instanced naive; do
    # shellcheck disable=SC2046
    bench objects "$path" "$n" --size 1920x1080 --render-path "$path" $(grid_view "$nx" "$ny" "$nz")
  done
done

echo "pixels" >&2
for size in 960x540 1280x720 1920x1080 2560x1440 3840x2160; do
  w=${size%x*}; h=${size#*x}
  mp=$(awk "BEGIN { printf \"%.3f\", $w * $h / 1e6 }")
  for path in instanced naive; do
    # shellcheck disable=SC2046
    bench megapixels "$path" "$mp" --size "$size" --render-path "$path" $(grid_view 25 20 20)
  done
done

echo "triangles" >&2
for n in 32 100 317 1000 2000; do
  tris=$(( 2 * n * (n / 2 - 1) ))  # sphere:N: N slices, N/2 stacks
  bench triangles "one sphere" "$tris" --size 1920x1080 --mesh "sphere:$n" --camera 0,0,2.6 \
    --target 0,0,0
done

echo "views" >&2
inside="--camera 1,0.3,8 --target 0.5,-0.5,-20 --far 200"
# shellcheck disable=SC2046,SC2086
for path in instanced naive; do
  bench views "$path" "10k cubes: whole grid in view (spacing 2)" --size 1920x1080 \
    --render-path "$path" $(grid_view 25 20 20)
done
for path in instanced naive; do
  bench views "$path" "10k cubes: whole grid in view (spacing 1.25)" --size 1920x1080 \
    --render-path "$path" --grid 25,20,20 --spacing 1.25 --camera 19,16,46 --target 0,0,0
done
for path in instanced naive; do
  bench views "$path" "10k cubes: camera inside the grid" --size 1920x1080 \
    --render-path "$path" --grid 25,20,20 $inside
done
for path in instanced naive; do
  bench views "$path" "100k cubes: camera inside the grid" --size 1920x1080 \
    --render-path "$path" --grid 50,50,40 $inside
done

mkdir -p "$root/docs/images"
"$CHART" <(grep -v '^views' "$csv") "$root/docs/images/scaling.png"
cp "$csv" "$root/docs/images/scaling.csv"

# The tables: one row per x, a column per series, and the ratio instanced / naive.
table() {
  local sweep=$1 label=$2
  awk -F, -v sweep="$sweep" -v label="$label" '
    $1 == sweep {
      if (!($3 in seen)) { seen[$3] = 1; xs[++n] = $3 }
      ms[$3, $2] = $4; if (!($2 in known)) { known[$2] = 1; names[++m] = $2 }
    }
    END {
      header = "| " label; rule = "|---"
      for (j = 1; j <= m; j++) { header = header " | " names[j] " (ms)"; rule = rule "|---:" }
      if (("instanced" in known) && ("naive" in known)) { header = header " | instanced / naive"; rule = rule "|---:" }
      print header " |"; print rule "|"
      for (i = 1; i <= n; i++) {
        row = "| " xs[i]
        for (j = 1; j <= m; j++) row = row sprintf(" | %.1f", ms[xs[i], names[j]])
        if (("instanced" in known) && ("naive" in known))
          row = row sprintf(" | %.2f", ms[xs[i], "instanced"] / ms[xs[i], "naive"])
        print row " |"
      }
    }' "$csv"
}
tables="$out/tables.md"
{
  echo "Measured by \`scripts/bench-scaling.sh\` ($frames frames a point after 10 warm-up, median; $(date -u +%Y-%m-%d), $("$P" bench --frames 1 --size 8x8 | sed -n 's/^renderer: //p'))."
  echo
  echo "Objects (cubes 2 apart, the whole grid in view, 1920x1080):"
  echo
  table objects objects
  echo
  echo "Pixels (10,000 cubes, the whole grid in view):"
  echo
  table megapixels megapixels
  echo
  echo "Triangles (one sphere filling most of a 1920x1080 view):"
  echo
  table triangles triangles
  echo
  echo "The goal's views (1920x1080; inside: the camera among the cubes, looking along the grid):"
  echo
  table views scene
  echo
  echo "![frame time against objects, pixels and triangles](images/scaling.png)"
} > "$tables"
cat "$tables"

if [ "$update" = 1 ]; then
  doc="$root/docs/PERFORMANCE.md"
  grep -q '<!-- scaling:begin -->' "$doc" || { echo "bench-scaling: no scaling markers in $doc" >&2; exit 2; }
  awk -v tables="$tables" '
    /<!-- scaling:begin -->/ { print; while ((getline line < tables) > 0) print line; skip = 1; next }
    /<!-- scaling:end -->/ { skip = 0 }
    !skip { print }' "$doc" > "$out/doc.md"
  mv "$out/doc.md" "$doc"
  echo "bench-scaling: updated $doc" >&2
fi
