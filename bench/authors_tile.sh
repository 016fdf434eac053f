#!/usr/bin/env bash
# Write the authors' base as a LAMMPS data file: one 20 d x 10 d tile (x < 20, y < 10; the file's
# 40 x 20 base is this tile repeated 2 x 2) of the frozen type-2 grains of LAMMPS's benchmark
# bench/data.chute (Grest is an author of both LAMMPS and the paper), its centres' top moved to
# z = 0 (fix chute/base's zbase), our density 6/pi (m = 1), box z from -3 to ZHI (default 46).
#   bench/authors_tile.sh OUT.data [ZHI]
# The LAMMPS source tree: LAMMPS_SOURCE_DIR, else the one setup.sh unpacked into the cache.
set -euo pipefail
out=${1:?usage: authors_tile.sh OUT.data [ZHI]}
zhi=${2:-46}
src=${LAMMPS_SOURCE_DIR:-$(ls -d "${XDG_CACHE_HOME:-$HOME/.cache}"/chutecorr/src/lammps-*/ 2>/dev/null | head -1)}
data=$src/bench/data.chute
[ -f "$data" ] || { echo "authors_tile.sh: no bench/data.chute in LAMMPS tree '$src' (set LAMMPS_SOURCE_DIR)" >&2; exit 1; }
# the shell's > truncated OUT before awk read it: an OUT that is the data file emptied it
[ -e "$out" ] && [ "$out" -ef "$data" ] && { echo "authors_tile.sh: OUT $out is the data file it reads" >&2; exit 1; }
awk -v zhi="$zhi" '/^Atoms/ { on = 1; next } /^Velocities/ { on = 0 }
  on && NF >= 7 && $2 == 2 && $5 < 20 && $6 < 10 { n++; x[n] = $5; y[n] = $6; z[n] = $7; if (n == 1 || $7 > top) top = $7 }
  END {
    if (n == 0) { print "authors_tile.sh: no type-2 grains found" > "/dev/stderr"; exit 1 }
    printf "chutecorr: base tile of LAMMPS bench/data.chute (%d grains), centres top %.5f moved to z = 0\n\n", n, top
    printf "%d atoms\n2 atom types\n\n0 20 xlo xhi\n0 10 ylo yhi\n-3 %s zlo zhi\n\nAtoms # sphere\n\n", n, zhi
    for (i = 1; i <= n; i++) printf "%d 2 1 1.909859317102744 %.6f %.6f %.6f 0 0 0\n", i, x[i], y[i], z[i] - top
  }' "$data" > "$out.part"
mv "$out.part" "$out"
