#!/usr/bin/env bash
# chutecorr set-up from nothing, on Debian bookworm.
#
#   ./setup.sh demo      install, build, run examples/demo.sh
#   ./setup.sh test      install, build, run the whole test suite (ctest)
#   ./setup.sh build     install and build only
#   ./setup.sh lammps    install dependencies and build (or reuse) LAMMPS only
#
# Environment:
#   LAMMPS_SOURCE_DIR   use this LAMMPS source tree (the folder holding cmake/ and src/)
#                       instead of Debian's source package
#   CHUTECORR_CACHE     where LAMMPS builds are cached (default ~/.cache/chutecorr)
#   BUILD_DIR           the project's build folder (default ./build)
#   JOBS                parallel build jobs (default: number of cores)
#
# Idempotent: a second run reuses the apt packages, the LAMMPS build (cached outside the repo,
# keyed by LAMMPS version and build options) and the project's build folder.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
action=${1:-build}
cache=${CHUTECORR_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/chutecorr}
build_dir=${BUILD_DIR:-$here/build}
jobs=${JOBS:-$(nproc)}

say() { printf '[setup] %s\n' "$*"; }
die() { printf '[setup] ERROR: %s\n' "$*" >&2; exit 1; }

# Open MPI refuses to run as root unless told; CI runs as root.
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

# ---------------------------------------------------------------- 1. Debian packages
packages=(build-essential cmake pkg-config dpkg-dev xz-utils jq
  openmpi-bin libopenmpi-dev libfftw3-dev libhdf5-dev libeigen3-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev googletest gzip)
install_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then say "Debian packages present"; return; fi
  say "installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -qq || die "apt-get update failed"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    >/dev/null || die "apt-get install failed for: ${missing[*]}"
}

# ---------------------------------------------------------------- 2. LAMMPS sources
# Options that the plugin must share with lmp (integer sizes, exceptions, MPI) are fixed here and
# are part of the cache key.
lammps_options=(-DCMAKE_BUILD_TYPE=Release -DBUILD_MPI=on -DPKG_GRANULAR=on -DPKG_PLUGIN=on
  -DBUILD_SHARED_LIBS=on -DLAMMPS_EXCEPTIONS=on -DLAMMPS_SIZES=smallbig -DBUILD_OMP=off
  -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off -DWITH_GZIP=on)

debian_lammps_source() {
  # Debian's source package, unpacked once into the cache.
  local ver
  ver=$(apt-cache show lammps 2>/dev/null | sed -n 's/^Version: //p' | head -1)
  [ -n "$ver" ] || { apt-get update -qq; ver=$(apt-cache show lammps | sed -n 's/^Version: //p' | head -1); }
  [ -n "$ver" ] || die "apt knows no package 'lammps'"
  local srcver=${ver%+b*}            # binNMU suffix is not part of the source version
  srcver=${srcver#*:}
  local dest=$cache/src/lammps-$srcver
  if [ -f "$dest/.complete" ]; then echo "$dest"; return; fi
  say "fetching Debian source package lammps $srcver" >&2
  local list=/etc/apt/sources.list.d/chutecorr-deb-src.sources
  if ! apt-get source --print-uris lammps >/dev/null 2>&1 || [ ! -f "$list" ]; then
    # A deb-src entry derived from apt's own Debian entry: same archive, no host name of ours.
    local base=/etc/apt/sources.list.d/debian.sources
    if [ -f "$base" ]; then
      sed 's/^Types: deb$/Types: deb-src/' "$base" > "$list.tmp"
    elif [ -f /etc/apt/sources.list ]; then
      grep -E '^deb ' /etc/apt/sources.list | sed 's/^deb /deb-src /' > "${list%.sources}.list"
    else
      die "found no apt sources to derive a deb-src entry from"
    fi
    [ -f "$list.tmp" ] && mv "$list.tmp" "$list"
    apt-get update -qq || die "apt-get update (with deb-src) failed"
  fi
  local work=$cache/src/download
  rm -rf "$work"; mkdir -p "$work"
  (cd "$work" && apt-get source -qq lammps >/dev/null) || die "apt-get source lammps failed"
  local tree
  tree=$(find "$work" -maxdepth 1 -mindepth 1 -type d -name 'lammps*' | head -1)
  [ -n "$tree" ] && [ -d "$tree/cmake" ] && [ -d "$tree/src/PLUGIN" ] ||
    die "the unpacked source has no cmake/ or src/PLUGIN"
  rm -rf "$dest"; mv "$tree" "$dest"; rm -rf "$work"
  touch "$dest/.complete"
  echo "$dest"
}

lammps_version_of() { sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$1/src/version.h" | tr -d ' '; }

build_lammps() {
  local src=$1
  [ -f "$src/cmake/CMakeLists.txt" ] || die "$src is not a LAMMPS source tree (no cmake/CMakeLists.txt)"
  local ver key
  ver=$(lammps_version_of "$src")
  key=$( (echo "$src"; printf '%s\n' "${lammps_options[@]}") | md5sum | cut -c1-10)
  local prefix=$cache/lammps-$ver-$key
  if [ -x "$prefix/install/bin/lmp" ] && [ -f "$prefix/.complete" ]; then
    say "reusing LAMMPS $ver build $prefix" >&2
    echo "$prefix"; return
  fi
  say "building LAMMPS $ver with GRANULAR+PLUGIN+MPI (shared) in $prefix (takes ~6 min on 2 cores)" >&2
  rm -rf "$prefix"; mkdir -p "$prefix/build"
  (cd "$prefix/build" &&
    cmake "$src/cmake" "${lammps_options[@]}" -DCMAKE_INSTALL_PREFIX="$prefix/install" \
      -DCMAKE_INSTALL_RPATH="$prefix/install/lib" >"$prefix/cmake.log" 2>&1 &&
    make -j"$jobs" >"$prefix/make.log" 2>&1 && make install >>"$prefix/make.log" 2>&1) ||
    die "LAMMPS build failed; see $prefix/cmake.log and $prefix/make.log"
  # (not `lmp -h | grep -q`: grep's early exit kills lmp with SIGPIPE, which pipefail reports)
  "$prefix/install/bin/lmp" -h > "$prefix/lmp-help.txt" 2>&1 ||
    die "the installed lmp does not run; see $prefix/lmp-help.txt"
  grep -q PLUGIN "$prefix/lmp-help.txt" || die "the LAMMPS build lacks the PLUGIN package"
  echo "$src" > "$prefix/source-dir"
  touch "$prefix/.complete"
  echo "$prefix"
}

# ---------------------------------------------------------------- 3. the project
build_project() {
  local prefix=$1 src
  src=$(cat "$prefix/source-dir")
  say "configuring chutecorr in $build_dir"
  cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release \
    -DLAMMPS_SOURCE_DIR="$src" -DLAMMPS_BUILD_DIR="$prefix/build" \
    -DLAMMPS_EXECUTABLE="$prefix/install/bin/lmp" >"$build_dir.cmake.log" 2>&1 ||
    { cat "$build_dir.cmake.log" >&2; die "cmake configure failed"; }
  say "building chutecorr"
  cmake --build "$build_dir" -j"$jobs" 2>&1 | tail -n 3 || true
  [ "${PIPESTATUS[0]}" = 0 ] || die "build failed (run: cmake --build $build_dir)"
}

start=$(date +%s)
install_packages
if [ -n "${LAMMPS_SOURCE_DIR:-}" ]; then
  lammps_src=$(cd "$LAMMPS_SOURCE_DIR" && pwd)
else
  lammps_src=$(debian_lammps_source)
fi
prefix=$(build_lammps "$lammps_src")
say "LAMMPS ready after $(( $(date +%s) - start )) s: $prefix/install/bin/lmp"
[ "$action" = lammps ] && exit 0

build_project "$prefix"
say "set-up done after $(( $(date +%s) - start )) s"

case "$action" in
  build) ;;
  demo) exec bash "$here/examples/demo.sh" ;;
  test) cd "$build_dir" && exec ctest --output-on-failure -j"${CTEST_JOBS:-2}" ;;
  *) die "unknown action '$action' (demo, test, build, lammps)" ;;
esac
