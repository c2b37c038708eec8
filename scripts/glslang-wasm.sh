#!/usr/bin/env bash
# Khronos glslang for the web page: Debian's source package 12.0.0 (the same version as the
# desktop's glslang-dev), fetched through a private apt folder (the system's sources and lists
# are not touched) and built once by Emscripten (no HLSL, optimizer or binaries), into a cache
# that outlives the build folder. Prints the cache folder: src/ (the sources), install/ (the
# headers and libraries). Usage: scripts/glslang-wasm.sh [CACHE]
set -euo pipefail

VERSION=12.0.0
cache=${1:-${PHONGLAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/phonglab}/glslang-$VERSION-wasm}
if [ -f "$cache/install/.built" ]; then
  echo "$cache"
  exit 0
fi
mkdir -p "$cache"
work=$(mktemp -d "$cache/.work.XXXXXX")
trap 'rm -rf "$work"' EXIT
started=$(date +%s)

# The source package: a deb-src entry of the machine's release in a folder of our own.
release=$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")
mkdir -p "$work/apt/parts" "$work/apt/lists/partial"
cat > "$work/apt/parts/sources.sources" <<EOF
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $release
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
apt_private=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$work/apt/parts"
  -o "Dir::State::Lists=$work/apt/lists" -o APT::Sandbox::User=root)
apt-get -qq "${apt_private[@]}" update >&2
(cd "$work" && apt-get -qq "${apt_private[@]}" source "glslang=$VERSION-2" >&2 ||
  apt-get -qq "${apt_private[@]}" source glslang >&2)
src=$(find "$work" -maxdepth 1 -type d -name "glslang-$VERSION*" | head -n 1)
if [ -z "$src" ]; then
  echo "glslang-wasm: no glslang-$VERSION source package came" >&2
  exit 1
fi

# Emscripten's optimizer needs Debian's node modules when another node comes first.
export NODE_PATH=/usr/share/nodejs
emcmake cmake -G Ninja -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DENABLE_HLSL=OFF -DENABLE_OPT=OFF -DENABLE_GLSLANG_BINARIES=OFF -DENABLE_SPVREMAPPER=OFF \
  -DENABLE_CTEST=OFF -DBUILD_TESTING=OFF -DENABLE_PCH=OFF -DBUILD_EXTERNAL=OFF \
  -DCMAKE_CXX_FLAGS=-fexceptions -DCMAKE_INSTALL_PREFIX="$work/install" >&2
cmake --build "$work/build" -j "$(nproc)" >&2
cmake --install "$work/build" >&2
# The default limits live beside glslang's binaries, which are not built: their source comes.
mkdir -p "$work/install/src"
cp "$src/StandAlone/ResourceLimits.cpp" "$work/install/src/"

rm -rf "$cache/install"
mv "$work/install" "$cache/install"
date +%s > "$cache/install/.built"
echo "glslang-wasm: built glslang $VERSION for the page in $(($(date +%s) - started)) s" >&2
echo "$cache"
