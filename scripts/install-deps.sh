#!/usr/bin/env bash
# Installs the Debian packages phonglab needs to build, test and run; only what is missing.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config clang-format
  # libraries the build links or includes
  libglfw3-dev libglm-dev libepoxy-dev libimgui-dev libstb-dev libcli11-dev
  nlohmann-json3-dev libgtest-dev libbenchmark-dev libegl-dev
  # Xlib's headers, which GLX's (epoxy/glx.h: the lab's partial present) include
  libx11-dev
  # the learner's GLSL as a tree (Khronos glslang's front end; its tools: the CMake package
  # names its validator)
  glslang-dev glslang-tools
  # meshes: the OBJ reader, and the reference's ray queries
  libtinyobjloader-dev libembree-dev
  # the labels' font (contact sheets) and the films' encoder (`phonglab animate`)
  fonts-dejavu-core ffmpeg
  # the OBJ corpus the loader is tested against
  assimp-testmodels
  # `make fuzz`: clang and its libFuzzer runtime
  clang libclang-rt-14-dev
  # the GL driver: Mesa's EGL and llvmpipe for machines without a GPU
  libegl-mesa0 libgl1-mesa-dri libgbm1
  # the lab's end-to-end test: a virtual X server, real input events, window capture
  xvfb xauth xdotool x11-utils imagemagick xclip
  # signals injected at chosen system calls (the CLI tests' interrupted writes)
  strace
  # the web page (`make web`): Emscripten for WebGL2; its tests run it in headless Chromium;
  # `make web-serve` uses Python's http.server
  emscripten chromium python3
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null; then SUDO="sudo"; else
    echo "install-deps: need root or sudo to install: ${missing[*]}" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# A fresh machine may have no package lists yet; refresh once, quietly.
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
