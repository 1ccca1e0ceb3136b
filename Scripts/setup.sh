#!/usr/bin/env bash
# Scripts/setup.sh [BUILD_DIR [CMAKE_ARGS...]]: everything a fresh Debian 12
# machine needs, then configure (with CMAKE_ARGS) and build. Safe to run
# again: installs only what is missing and rebuilds incrementally. BUILD_DIR
# defaults to ./build.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
shift $(($# > 0 ? 1 : 0))

packages=(
  build-essential cmake clang-format clang libclang-rt-14-dev
  paraview paraview-dev python3-paraview libopenmpi-dev libglew-dev
  qtbase5-dev qttools5-dev qttools5-dev-tools qtxmlpatterns5-dev-tools
  libglm-dev libopenimageio-dev openimageio-tools
  googletest libgtest-dev libbenchmark-dev python3-matplotlib
  xvfb xauth
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# Real meshes for the tests and the benchmark, in the build tree.
"$here/Scripts/cgal-meshes.sh" "$build/_deps/cgal-meshes"

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j"$(nproc)"
