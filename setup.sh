#!/usr/bin/env bash
# chutecorr set-up from nothing, on Debian bookworm.
#
#   ./setup.sh demo      install, build, run examples/demo.sh
#   ./setup.sh test      install, build, run the whole test suite (ctest)
#   ./setup.sh build     install and build only
#   ./setup.sh lammps    install dependencies and build (or reuse) LAMMPS only
#
# Environment:
#   LAMMPS              which LAMMPS to build from Debian's source packages: 2021 (default:
#                       29 Sep 2021 Update 2, Debian bookworm's), 2025 (4 Feb 2025, Debian
#                       trixie's source package) or 2026 (4 Jul 2026, Debian forky's and sid's),
#                       the newer two fetched through a temporary deb-src entry
#   LAMMPS_SOURCE_DIR   use this LAMMPS source tree (the folder holding cmake/ and src/)
#                       instead of Debian's source package
#   CHUTECORR_CMAKE_ARGS  more arguments for the project's cmake configure (words)
#   CHUTECORR_CACHE     where LAMMPS builds are cached (default ~/.cache/chutecorr)
#   BUILD_DIR           the project's build folder (default ./build)
#   JOBS                parallel build jobs (default: number of cores)
#
# Idempotent: a second run reuses the apt packages, the LAMMPS build (cached outside the repo,
# keyed by LAMMPS version and build options) and the project's build folder.
# Every step that fails stops the set-up with the step's name and the tail of its log.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
action=${1:-build}
# a misspelt action is said before anything is installed or built
case "$action" in
  demo | test | build | lammps) ;;
  *) printf "[setup] ERROR: unknown action '%s' (demo, test, build, lammps)\n" "$action" >&2; exit 1 ;;
esac
cache=${CHUTECORR_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/chutecorr}
build_dir=${BUILD_DIR:-$here/build}
jobs=${JOBS:-$(nproc)}
lammps_choice=${LAMMPS:-2021}
logs=$cache/logs
mkdir -p "$logs"

say() { printf '[setup] %s\n' "$*"; }
die() { printf '[setup] ERROR: %s\n' "$*" >&2; exit 1; }
# run STEP LOG CMD...: run CMD with its output in LOG; on failure name the step, show the log's
# tail and stop (never `cmd | tail`, whose status is tail's).
run() {
  local step=$1 log=$2
  shift 2
  if ! "$@" >"$log" 2>&1; then
    printf '[setup] ERROR: step "%s" failed: %s\n[setup] last lines of %s:\n' "$step" "$*" "$log" >&2
    tail -n 25 "$log" >&2
    exit 1
  fi
}

# Open MPI refuses to run as root unless told; CI runs as root.
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

# ---------------------------------------------------------------- 1. Debian packages
packages=(build-essential cmake pkg-config dpkg-dev xz-utils jq
  openmpi-bin libopenmpi-dev libfftw3-dev libhdf5-dev libeigen3-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev googletest gzip hdf5-tools
  python3 python3-h5py python3-numpy)
install_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then say "Debian packages present"; return; fi
  say "installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  run "apt-get update" "$logs/apt-update.log" $sudo apt-get update
  run "apt-get install" "$logs/apt-install.log" env DEBIAN_FRONTEND=noninteractive \
    $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

# ---------------------------------------------------------------- 2. LAMMPS sources
# Options that the plugin must share with lmp (integer sizes, exceptions, MPI) are fixed here and
# are part of the cache key.
# LAMMPS_EXCEPTIONS is an option only before 2023 (always on since); it changes the Error class.
lammps_options_for() {  # SOURCE_TREE; prints one option a line
  local year exceptions=()
  year=$(lammps_version_of "$1" | grep -o '[0-9]\{4\}$' || echo 0)
  [ "$year" -lt 2023 ] && exceptions=(-DLAMMPS_EXCEPTIONS=on)
  printf '%s\n' -DCMAKE_BUILD_TYPE=Release -DBUILD_MPI=on -DPKG_GRANULAR=on -DPKG_PLUGIN=on \
    -DBUILD_SHARED_LIBS=on "${exceptions[@]}" -DLAMMPS_SIZES=smallbig -DBUILD_OMP=off \
    -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off -DWITH_GZIP=on
}

lammps_version_of() { sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$1/src/version.h" | tr -d ' '; }

# keep_unpacked_tree WORK DEST: the LAMMPS tree unpacked in WORK (its one lammps* folder, or WORK
# itself: the 2026 tarball has no top folder) becomes the cached DEST (marked complete), if it is
# one; prints DEST
keep_unpacked_tree() {
  local work=$1 dest=$2 tree
  tree=$(find "$work" -maxdepth 1 -mindepth 1 -type d -name 'lammps*' | head -1)
  [ -n "$tree" ] || tree=$work
  [ -d "$tree/cmake" ] && [ -d "$tree/src/PLUGIN" ] ||
    die "the unpacked source in $work has no cmake/ or src/PLUGIN"
  rm -rf "$dest"; mv "$tree" "$dest"; rm -rf "$work"
  touch "$dest/.complete"
  echo "$dest"
}

# LAMMPS from a newer Debian suite's source package, on bookworm: a temporary deb-src entry for
# those suites, derived from apt's own Debian entry (no host name of ours), removed after.
#   LAMMPS=2025: 4 Feb 2025, trixie's (Debian 13)
#   LAMMPS=2026: 4 Jul 2026, forky's and sid's (Debian testing and unstable: a later upload there
#                replaces it, and then LAMMPS_SOURCE_DIR is the way)
trixie_lammps_version=20250204+dfsg.1-2
forky_lammps_version=20260704+dfsg-2
newer_lammps_source() {  # LABEL SUITES VERSION; prints the unpacked tree
  local label=$1 suites=$2 version=$3
  local dest=$cache/src/lammps-$version
  if [ -f "$dest/.complete" ]; then echo "$dest"; return; fi
  say "fetching Debian's source package lammps $version ($suites)" >&2
  local base=/etc/apt/sources.list.d/debian.sources
  [ -f "$base" ] || die "no $base to derive a deb-src entry for $suites from"
  local list=/etc/apt/sources.list.d/chutecorr-$label-src.sources
  # the first stanza (the main archive), as deb-src for those suites only
  awk 'BEGIN { RS = ""; ORS = "\n" } NR == 1' "$base" |
    sed -e 's/^Types: .*/Types: deb-src/' -e "s/^Suites: .*/Suites: $suites/" > "$list"
  local work=$cache/src/download-$label
  rm -rf "$work"; mkdir -p "$work/unpacked"
  local ok=1
  apt-get update >"$logs/apt-update-$label.log" 2>&1 || ok=0
  # the .dsc is not always served; the orig tarball is what we need
  (cd "$work" && apt-get source --download-only "lammps=$version") \
    >"$logs/apt-source-$label.log" 2>&1 || true
  rm -f "$list"
  apt-get update >>"$logs/apt-update-$label.log" 2>&1 || true
  local tarball
  tarball=$(find "$work" -maxdepth 1 -name 'lammps_*.orig.tar.*' | head -1)
  if [ "$ok" = 0 ] || [ -z "$tarball" ]; then
    printf '[setup] ERROR: step "fetch LAMMPS %s source" failed\n' "$label" >&2
    tail -n 25 "$logs/apt-update-$label.log" "$logs/apt-source-$label.log" >&2
    exit 1
  fi
  run "unpack LAMMPS $label source" "$logs/unpack-$label.log" tar -xf "$tarball" -C "$work/unpacked"
  keep_unpacked_tree "$work/unpacked" "$dest"
  rm -rf "$work"
}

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
    run "apt-get update (deb-src)" "$logs/apt-update-src.log" apt-get update
  fi
  local work=$cache/src/download
  rm -rf "$work"; mkdir -p "$work"
  (cd "$work" && apt-get source lammps) >"$logs/apt-source.log" 2>&1 || {
    printf '[setup] ERROR: step "fetch LAMMPS source" failed: apt-get source lammps\n' >&2
    tail -n 25 "$logs/apt-source.log" >&2
    exit 1
  }
  keep_unpacked_tree "$work" "$dest"
}

build_lammps() {
  local src=$1
  [ -f "$src/cmake/CMakeLists.txt" ] || die "$src is not a LAMMPS source tree (no cmake/CMakeLists.txt)"
  local ver key
  ver=$(lammps_version_of "$src")
  local options
  mapfile -t options < <(lammps_options_for "$src")
  key=$( (echo "$src"; printf '%s\n' "${options[@]}") | md5sum | cut -c1-10)
  local prefix=$cache/lammps-$ver-$key
  if [ -x "$prefix/install/bin/lmp" ] && [ -f "$prefix/.complete" ]; then
    say "reusing LAMMPS $ver build $prefix" >&2
    echo "$prefix"; return
  fi
  say "building LAMMPS $ver with GRANULAR+PLUGIN+MPI (shared) in $prefix (takes ~6 min on 2 cores)" >&2
  rm -rf "$prefix"; mkdir -p "$prefix/build"
  run "LAMMPS configure" "$prefix/cmake.log" cmake -S "$src/cmake" -B "$prefix/build" "${options[@]}" \
    -DCMAKE_INSTALL_PREFIX="$prefix/install" -DCMAKE_INSTALL_RPATH="$prefix/install/lib"
  run "LAMMPS build" "$prefix/make.log" cmake --build "$prefix/build" -j"$jobs"
  run "LAMMPS install" "$prefix/install.log" cmake --install "$prefix/build"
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
  mkdir -p "$build_dir"
  say "configuring chutecorr in $build_dir"
  # shellcheck disable=SC2086  # CHUTECORR_CMAKE_ARGS is a list of words on purpose
  run "project configure" "$build_dir/setup-configure.log" cmake -S "$here" -B "$build_dir" \
    -DCMAKE_BUILD_TYPE=Release -DLAMMPS_SOURCE_DIR="$src" -DLAMMPS_BUILD_DIR="$prefix/build" \
    -DLAMMPS_EXECUTABLE="$prefix/install/bin/lmp" ${CHUTECORR_CMAKE_ARGS:-}
  say "building chutecorr"
  run "project build" "$build_dir/setup-build.log" cmake --build "$build_dir" -j"$jobs"
}

start=$(date +%s)
install_packages
if [ -n "${LAMMPS_SOURCE_DIR:-}" ]; then
  lammps_src=$(cd "$LAMMPS_SOURCE_DIR" && pwd) || die "LAMMPS_SOURCE_DIR=$LAMMPS_SOURCE_DIR is not a folder"
else
  case $lammps_choice in
    2021) lammps_src=$(debian_lammps_source) ;;
    2025) lammps_src=$(newer_lammps_source 2025 trixie "$trixie_lammps_version") ;;
    2026) lammps_src=$(newer_lammps_source 2026 "forky sid" "$forky_lammps_version") ;;
    *) die "LAMMPS=$lammps_choice: choose 2021, 2025 or 2026 (or set LAMMPS_SOURCE_DIR)" ;;
  esac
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
