# Scripts/paths.sh: sourced by the scripts. Where the ParaView they build
# against keeps its VTK, and where a build tree put the plugin, read from the
# installation and the build tree rather than written for one version.

# li_paraview_vtk_dir: the CMake directory of the newest installed ParaView's
# VTK (e.g. /usr/lib/x86_64-linux-gnu/cmake/paraview-5.13/vtk).
li_paraview_vtk_dir() {
  local dir
  dir=$(ls -d /usr/lib/*/cmake/paraview-*/vtk /usr/lib/cmake/paraview-*/vtk 2>/dev/null | sort -V | tail -1)
  [ -n "$dir" ] || { echo "no ParaView CMake files under /usr/lib (Scripts/setup.sh installs paraview-dev)" >&2; return 1; }
  echo "$dir"
}

# li_plugin BUILD_DIR: the plugin library a build tree made (its CMake cache
# records the plugin directory, lib/paraview-X.Y/plugins).
li_plugin() {
  local dir
  dir=$(sed -n 's/^LOCALILLUMINATION_PLUGIN_DIR:INTERNAL=//p' "$1/CMakeCache.txt" 2>/dev/null)
  [ -n "$dir" ] && [ -f "$dir/LocalIllumination/LocalIllumination.so" ] ||
    { echo "no plugin in the build tree $1 (configured with LOCALILLUMINATION_BUILD_PLUGIN=ON?)" >&2; return 1; }
  echo "$dir/LocalIllumination/LocalIllumination.so"
}
