#!/usr/bin/env bash
# setup.sh must never hide a failure: a project tree with a missing header, and a LAMMPS tree that
# is not one, both end in a non-zero exit naming the failed step (and never "set-up done"); a
# misspelt action ends in one before anything is built.
#   broken_build.sh REPO LAMMPS_SOURCE_DIR
# The first case copies the repository's sources (no .git, no build folders), deletes one header
# and runs the copy's setup.sh build against the LAMMPS build already cached for LAMMPS_SOURCE_DIR.
set -uo pipefail
repo=$1 lammps_src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

mkdir -p "$tmp/repo"
(cd "$repo" && tar --exclude=./.git --exclude='./build*' -cf - .) | tar -xf - -C "$tmp/repo"
rm "$tmp/repo/lammps-plugin/core/geometry.h"
out=$(BUILD_DIR="$tmp/build" LAMMPS_SOURCE_DIR="$lammps_src" bash "$tmp/repo/setup.sh" build 2>&1)
status=$?
[ $status -ne 0 ] || fail "setup.sh build exited 0 on a broken build: $out"
grep -q 'step "project build" failed' <<<"$out" || fail "the failed step is not named: $out"
grep -q 'geometry.h' <<<"$out" || fail "the log's tail is not shown: $out"
grep -q 'set-up done' <<<"$out" && fail "it still says set-up done: $out"

mkdir -p "$tmp/notlammps"
out=$(BUILD_DIR="$tmp/build2" LAMMPS_SOURCE_DIR="$tmp/notlammps" bash "$repo/setup.sh" build 2>&1)
[ $? -ne 0 ] || fail "setup.sh build exited 0 for a folder that is no LAMMPS tree: $out"
grep -q 'is not a LAMMPS source tree' <<<"$out" || fail "no clear message: $out"
# a misspelt action: said before anything is installed or built (it used to build first)
out=$(BUILD_DIR="$tmp/build3" bash "$repo/setup.sh" tset 2>&1)
[ $? -ne 0 ] || fail "setup.sh tset exited 0: $out"
grep -q "unknown action 'tset'" <<<"$out" || fail "no clear message for a misspelt action: $out"
[ -e "$tmp/build3" ] && fail "setup.sh tset configured a build folder before refusing"
echo "PASS: setup.sh reports the three failures"
