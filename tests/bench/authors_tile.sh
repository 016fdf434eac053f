#!/usr/bin/env bash
# bench/authors_tile.sh on a made-up LAMMPS tree whose bench/data.chute holds three base grains
# (type 2; one outside the 20 d x 10 d tile) and a flowing one: the tile's two, their top moved to
# z = 0; an OUT that is the data file itself (through a link) is refused and the file left whole.
#   authors_tile.sh REPO
set -euo pipefail
repo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/lammps/bench"
printf 'data\n\n4 atoms\n\nAtoms\n\n1 2 1 1 3 4 1.5\n2 2 1 1 5 6 0.5\n3 2 1 1 25 6 0.9\n4 1 1 1 3 4 9\n\nVelocities\n\n1 0 0 0\n' \
  > "$tmp/lammps/bench/data.chute"
cp "$tmp/lammps/bench/data.chute" "$tmp/orig"
export LAMMPS_SOURCE_DIR=$tmp/lammps
bash "$repo/bench/authors_tile.sh" "$tmp/tile.data" 46
z=$(awk '/^Atoms/ { on = 1; next } on && NF >= 7 { printf "%s ", $7 }' "$tmp/tile.data")
[ "$z" = "0.000000 -1.000000 " ] || { echo "tile z: '$z' (expected 0.000000 -1.000000)" >&2; exit 1; }
grep -q "^2 atoms" "$tmp/tile.data" || { echo "tile: not 2 atoms" >&2; exit 1; }
ln -s lammps/bench/data.chute "$tmp/link"
if bash "$repo/bench/authors_tile.sh" "$tmp/link" 2> "$tmp/err"; then echo "OUT = data file not refused" >&2; exit 1; fi
grep -q "is the data file" "$tmp/err" || { echo "refusal: $(cat "$tmp/err")" >&2; exit 1; }
cmp "$tmp/lammps/bench/data.chute" "$tmp/orig"
echo "authors_tile.sh: the tile's 2 base grains, top at 0; its data file never written over"
