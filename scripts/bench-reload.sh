#!/usr/bin/env bash
# Live shaders: from a save of a shader file to the first frame drawn with the rebuilt program,
# in the lab under a private Xvfb (lab --shader-dir on a fresh export). Each save writes a new
# value into the file, so that no shader cache (Mesa's, llvmpipe's) can answer it.
#
# Usage: scripts/bench-reload.sh [PHONGLAB] [N]
#   PHONGLAB  default build/release/src/phonglab
#   N         saves of each file, default 8
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,9s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
P=$(realpath "${1:-build/release/src/phonglab}")
N=${2:-8}
[[ -x $P ]] || { echo "bench-reload: $P is not an executable (build it first)" >&2; exit 2; }
command -v Xvfb >/dev/null || { echo "bench-reload: needs Xvfb (scripts/install-deps.sh)" >&2; exit 2; }

WORK=$(mktemp -d)
trap 'kill "${LAB:-}" "${XPID:-}" 2>/dev/null || true; rm -rf "$WORK"' EXIT
"$P" shaders --export "$WORK/shaders" >/dev/null
Xvfb :78 -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
XPID=$!
sleep 1
DISPLAY=:78 PHONGLAB_LAYOUT_FILE="$WORK/layout.txt" "$P" lab --shader-dir "$WORK/shaders" \
  --size 800x600 >"$WORK/lab.log" 2>&1 &
LAB=$!
for _ in $(seq 100); do [[ -s $WORK/layout.txt ]] && break; sleep 0.1; done
sleep 2  # past start-up's compiles

python3 - "$WORK" "$N" <<'PY'
import random, statistics, sys, time
work, n = sys.argv[1], int(sys.argv[2])
def state():
    d = {}
    try:
        for line in open(work + "/layout.txt"):
            if line.startswith("@"):
                k, v = line[1:].rstrip("\n").split("\t", 1)
                d[k] = v
    except OSError:
        pass
    return d
# The file, a line of it, and how to change that line's value.
edits = [
    ("lighting.glsl", "    return pow(max(cosine, 0.0), shininess);",
     lambda v: "    return pow(max(cosine, 0.0), shininess) * %.6f;" % v),
    ("object.frag", "    FragColor = vec4(viewColor(TERM_VIEW, sums, material.color, frame.normalToWorld), 1.0);",
     lambda v: "    FragColor = vec4(viewColor(TERM_VIEW, sums, material.color, frame.normalToWorld) * %.6f, 1.0);" % v),
]
print("file            save -> frame drawn with it (ms): median  min  max   (n)")
for name, line, change in edits:
    path = work + "/shaders/" + name
    original = open(path).read()
    assert line in original, name
    times = []
    for _ in range(n):
        before = int(state().get("shader_reloads", "0"))
        text = original.replace(line, change(random.uniform(0.9, 1.0)))
        start = time.monotonic()
        with open(path, "w") as f:
            f.write(text)
        while int(state().get("shader_reloads", "-1")) <= before:
            if time.monotonic() - start > 5:
                sys.exit("bench-reload: no reload within 5 s of saving " + name)
            time.sleep(0.001)
        times.append((time.monotonic() - start) * 1000)
        time.sleep(0.3)
    with open(path, "w") as f:
        f.write(original)
    time.sleep(0.5)
    print("%-15s %45.0f %4.0f %4.0f   (%d)" % (name, statistics.median(times), min(times), max(times), n))
PY
grep -c "reloaded" "$WORK/lab.log" | sed 's/^/reloads the lab reported: /'
grep "reloaded" "$WORK/lab.log" | tail -1 | sed 's/^/last: /'
