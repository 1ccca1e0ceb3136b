#!/usr/bin/env bash
# Scripts/chroot.sh TARGET [COMMAND...]: run COMMAND (default: the whole test
# suite, the demo and the installed consumer, as Scripts/test.sh and
# Scripts/demo.sh do on a fresh machine) in a Debian chroot that has the
# software TARGET names, with this source tree mounted at its own path:
#
#   paraview-5.13   Debian 13 (trixie): ParaView 5.13 and its VTK 9.3, Qt 6
#   vtk-9.1         Debian 12 (bookworm): Debian's VTK 9.1 (libvtk9-dev), no
#                   ParaView (it conflicts with paraview-dev on a Debian 12 host)
#
# The chroot is made by debootstrap from the Debian archive this machine's apt
# uses (its URI is read from the apt sources at run time) and the packages are
# Scripts/setup.sh's own list for that release, installed by setup.sh inside;
# it is cached in $LI_CHROOT_CACHE (default /var/cache/localillumination) and
# made again when it is missing or its recipe (this script and setup.sh)
# changed (LI_CHROOT_KEEP=1 keeps an existing one, for work on a branch whose
# package list differs). Builds go to build-TARGET/ in the source tree. Needs root.
#
#   bash Scripts/chroot.sh paraview-5.13                # suite + demo on ParaView 5.13
#   bash Scripts/chroot.sh vtk-9.1                      # suite on VTK 9.1 without ParaView
#   bash Scripts/chroot.sh paraview-5.13 --prepare      # only make the chroot
#   bash Scripts/chroot.sh paraview-5.13 bash           # a shell inside
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
target=${1:?"usage: $0 paraview-5.13|vtk-9.1 [--prepare | COMMAND...]"}
shift
case "$target" in
  paraview-5.13) suite=trixie; flavour=paraview ;;
  vtk-9.1) suite=bookworm; flavour=vtk ;;
  *) echo "chroot: unknown target '$target' (paraview-5.13 or vtk-9.1)" >&2; exit 2 ;;
esac
[ "$(id -u)" -eq 0 ] || { echo "chroot: needs root (debootstrap, mount, chroot)" >&2; exit 1; }
cache=${LI_CHROOT_CACHE:-/var/cache/localillumination}
root="$cache/$target"
build="$here/build-$target"

# The Debian archive (and its security archive) this machine's apt uses:
# the first URIs of a stanza of the deb822 sources, or the first deb line of
# sources.list. Printed, never written into a file of the tree.
archive_uri() { # archive_uri security|main
  local want=$1 uri="" suites="" line f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    while IFS= read -r line || [ -n "$line" ]; do
      case "$line" in
        URIs:*) uri=${line#URIs:} ;;
        Suites:*) suites=${line#Suites:} ;;
        "")
          if [ -n "$uri" ] && [ -n "$suites" ]; then
            if { [ "$want" = security ] && [[ $suites == *-security* ]]; } ||
              { [ "$want" = main ] && [[ $suites != *-security* ]]; }; then
              echo "${uri%% }" | awk '{print $1}'
              return 0
            fi
          fi
          uri="" suites="" ;;
      esac
    done < <(cat "$f"; echo)
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    while read -r kind uri rest; do
      [ "$kind" = deb ] || continue
      [[ $uri == \[* ]] && { uri=$(echo "$rest" | awk '{print $1}'); rest=${rest#* }; }
      if { [ "$want" = security ] && [[ $rest == *-security* ]]; } ||
        { [ "$want" = main ] && [[ $rest != *-security* ]]; }; then
        echo "$uri"
        return 0
      fi
    done <"$f"
  done
  return 1
}

mounts=()
unmount_all() {
  local m
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
    m=${mounts[$i]}
    umount -l "$m" 2>/dev/null || true
  done
  mounts=()
}
trap unmount_all EXIT
bind() { # bind SOURCE DIR_IN_ROOT_DIR
  mkdir -p "$2"
  mountpoint -q "$2" || { mount --bind "$1" "$2"; mounts+=("$2"); }
}
mount_system() { # mount_system ROOT
  local r=$1
  mkdir -p "$r/proc" "$r/dev" "$r/sys"
  mountpoint -q "$r/proc" || { mount -t proc proc "$r/proc"; mounts+=("$r/proc"); }
  bind /dev "$r/dev"
  bind /dev/pts "$r/dev/pts"
  bind /dev/shm "$r/dev/shm"
  bind /sys "$r/sys"
  cp -L /etc/resolv.conf "$r/etc/resolv.conf" 2>/dev/null || true
}

# The recipe: what the chroot's contents depend on, the release and its
# package list (Scripts/setup.sh's). A different recipe makes the chroot
# again. Raise the version when a step of prepare() changes.
recipe_version=1
flags=()
[ "$flavour" = vtk ] && flags+=(--vtk-only)
recipe="$recipe_version $suite $(bash "$here/Scripts/setup.sh" "${flags[@]}" --list-packages "$suite")"

prepare() {
  if [ -f "$root/.li-recipe" ] && [ "$(cat "$root/.li-recipe")" = "$recipe" ]; then
    return 0
  fi
  if [ -f "$root/.li-recipe" ] && [ -n "${LI_CHROOT_KEEP:-}" ]; then
    echo "chroot: $target's recipe differs from this tree's; kept as it is (LI_CHROOT_KEEP)" >&2
    return 0
  fi
  local uri security partial="$root.partial" start=$SECONDS
  uri=$(archive_uri main) || { echo "chroot: no Debian archive in this machine's apt sources" >&2; exit 1; }
  security=$(archive_uri security || true)
  echo "chroot: making $target ($suite) in $root from the apt sources' archive"
  command -v debootstrap >/dev/null || {
    apt-get -o DPkg::Lock::Timeout=900 update -qq
    DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=900 install -y -qq debootstrap >/dev/null
  }
  unmount_all
  umount -R -l "$partial" 2>/dev/null || true
  rm -rf "$partial" "$root"
  mkdir -p "$cache"
  debootstrap --variant=minbase "$suite" "$partial" "$uri" >"$cache/$target.debootstrap.log" 2>&1 ||
    { tail -30 "$cache/$target.debootstrap.log"; exit 1; }
  {
    echo "deb $uri $suite main"
    echo "deb $uri $suite-updates main"
    [ -z "$security" ] || echo "deb $security $suite-security main"
  } >"$partial/etc/apt/sources.list"
  echo "chroot: debootstrap took $((SECONDS - start)) s"
  mount_system "$partial"
  bind "$here" "$partial$here"
  # Scripts/setup.sh installs its list for the chroot's release (and applies
  # that release's packaging workarounds).
  chroot "$partial" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
    bash "$here/Scripts/setup.sh" "${flags[@]}" --install-only
  chroot "$partial" apt-get clean
  unmount_all
  echo "$recipe" >"$partial/.li-recipe"
  mv "$partial" "$root"
  echo "chroot: $target ready in $((SECONDS - start)) s"
}

prepare
[ "${1:-}" = --prepare ] && exit 0

mount_system "$root"
bind "$here" "$root$here"
env_in=(/usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 TERM="${TERM:-dumb}"
  CI="${CI:-}" LI_REGENERATE_BASELINES="${LI_REGENERATE_BASELINES:-}")
if [ $# -gt 0 ]; then
  chroot "$root" "${env_in[@]}" bash -c 'cd "$0" && exec "$@"' "$here" "$@"
  exit
fi
# The default: what CI runs there.
chroot "$root" "${env_in[@]}" bash "$here/Scripts/test.sh" "${flags[@]}" "$build"
if [ "$flavour" = paraview ]; then
  chroot "$root" "${env_in[@]}" bash "$here/Scripts/demo.sh" --build "$build" "$build/demo.png"
fi
