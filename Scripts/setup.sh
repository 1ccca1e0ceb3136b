#!/usr/bin/env bash
# Scripts/setup.sh [--vtk-only] [--install-only] [BUILD_DIR [CMAKE_ARGS...]]:
# everything a fresh Debian machine needs, then configure (with CMAKE_ARGS)
# and build. Safe to run again: installs only what is missing and rebuilds
# incrementally. BUILD_DIR defaults to ./build.
#
#   Debian 12 (bookworm)  ParaView 5.11 and its VTK 9.2, Qt 5
#   Debian 13 (trixie)    ParaView 5.13 and its VTK 9.3, Qt 6
#   --vtk-only            Debian 12's VTK 9.1 (libvtk9-dev) without ParaView:
#                         the modules, the Python package and their tests,
#                         no plugin (libvtk9-dev conflicts with paraview-dev)
#   --install-only        install the packages, build nothing
#   --list-packages [RELEASE]  print the package list (of RELEASE, default
#                         this machine's) and exit (Scripts/chroot.sh's recipe)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
vtk_only=0
install_only=0
list_only=0
release=$(. /etc/os-release && echo "${VERSION_CODENAME:-unknown}")
while [ $# -gt 0 ]; do
  case "$1" in
    --vtk-only) vtk_only=1; shift ;;
    --install-only) install_only=1; shift ;;
    --list-packages)
      list_only=1
      shift
      if [ $# -gt 0 ] && [[ $1 != --* ]]; then release=$1; shift; fi ;;
    *) break ;;
  esac
done
build=${1:-"$here/build"}
shift $(($# > 0 ? 1 : 0))

common=(build-essential cmake libglm-dev libopenimageio-dev openimageio-tools
  googletest libgtest-dev libbenchmark-dev xvfb xauth libgl1-mesa-dri)
case "$release/$vtk_only" in
  bookworm/0)
    packages=("${common[@]}" clang-format clang libclang-rt-14-dev
      paraview paraview-dev python3-paraview libopenmpi-dev libglew-dev
      qtbase5-dev qttools5-dev qttools5-dev-tools qtxmlpatterns5-dev-tools python3-matplotlib) ;;
  trixie/0)
    # libfreetype-dev, libdouble-conversion-dev: paraview-dev 5.13 does not
    # depend on them, but its VTK's CMake config needs Freetype::Freetype and
    # double-conversion. libhdf5-openmpi-dev and libnetcdf-dev: its VTK's
    # config needs hdf5::hdf5 and NetCDF::NetCDF (CMakeLists.txt finds them
    # before ParaView). python3-dev: ParaView's config needs Python3's
    # development component. qt6-documentation-tools:
    # qhelpgenerator, for the plugin's help pages. clang-format (19) only to
    # say that the formatting is decided by Debian 12's clang-format 14
    # (Testing/CMakeLists.txt).
    packages=("${common[@]}" clang-format clang libclang-rt-19-dev
      paraview paraview-dev python3-paraview libopenmpi-dev libglew-dev libfreetype-dev
      libhdf5-openmpi-dev libnetcdf-dev libdouble-conversion-dev python3-dev qt6-base-dev qt6-tools-dev qt6-tools-dev-tools
      qt6-documentation-tools python3-matplotlib) ;;
  bookworm/1)
    packages=("${common[@]}" clang-format libvtk9-dev python3-dev python3-numpy) ;;
  *)
    echo "setup: Debian 12 (bookworm) or 13 (trixie) expected, found '$release'$([ $vtk_only = 1 ] && echo ' (--vtk-only: Debian 12 only)')" >&2
    exit 1 ;;
esac
if [ "$list_only" = 1 ]; then
  echo "${packages[*]}"
  exit 0
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  # Wait for another apt (Scripts/chroot.sh may be installing debootstrap).
  lock=(-o DPkg::Lock::Timeout=900)
  $sudo apt-get "${lock[@]}" update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get "${lock[@]}" install -y -qq "${missing[@]}" >/dev/null
fi

if [ "$release/$vtk_only" = trixie/0 ]; then
  # Debian 13's ParaView 5.13 packaging bug: its CMake files name 180 Python
  # extension modules vtkmodules/X.so, but the package installs them as
  # X.cpython-3Y-<triplet>.so, so find_package(ParaView) fails on a missing
  # file. A symlink X.so -> the installed name, for each one that is missing.
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  find /usr/lib/python3/dist-packages/vtkmodules /usr/lib/python3/dist-packages/paraview \
    -name '*.cpython-*.so' 2>/dev/null | while read -r f; do
    link="${f%%.cpython-*}.so"
    [ -e "$link" ] || $sudo ln -s "$(basename "$f")" "$link"
  done
fi
[ "$install_only" = 1 ] && exit 0

# Real meshes for the tests and the benchmark, in the build tree.
"$here/Scripts/cgal-meshes.sh" "$build/_deps/cgal-meshes"

args=(-DCMAKE_BUILD_TYPE=Release)
if [ "$vtk_only" = 1 ]; then
  args+=(-DLOCALILLUMINATION_BUILD_PLUGIN=OFF -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/vtk-9.1)
fi
mkdir -p "$(dirname "$build")"
cmake -S "$here" -B "$build" "${args[@]}" "$@" >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j"$(nproc)"
