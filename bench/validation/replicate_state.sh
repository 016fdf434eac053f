#!/usr/bin/env bash
# A larger base from an equilibrated smaller one (Appendix B's 40 d x 40 d from the 20 d x 20 d
# state): tile SRC N x N in the plane (LAMMPS replicate), run RELAX steps so that the copies
# decorrelate (their velocity fluctuations forget each other within ~1 tau0; 10 tau0 by default),
# and commit the result as inputs/states/DST.data.gz with the step count SRC's + RELAX. The base
# of the tiled state repeats with the small base's period (a difference to a new 40 x 40 base).
#   bench/validation/replicate_state.sh SRC DST THETA [N] [RELAX]
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
src=$1 dst=$2 theta=$3 n=${4:-2} relax=${5:-100000}
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/$dst
mkdir -p "$runs"
cd "$runs"
private_copies
"$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var start "$here/inputs/states/$src.data.gz" \
  -var replicate "$n" -var theta "$theta" -var run "$relax" -var thermo 10000 -var out relax \
  -log log.relax -screen none
gzip -c relax.data > "$here/inputs/states/$dst.data.gz"
echo $(( $(cat "$here/inputs/states/$src.steps") + relax )) > "$here/inputs/states/$dst.steps"
echo "replicate_state.sh: $dst from $src x $n x $n, $relax relaxation steps"
