#!/usr/bin/env bash
# A larger base from an equilibrated smaller one (Appendix B's 40 d x 40 d from the 20 d x 20 d
# state): tile SRC N x N in the plane (LAMMPS replicate), run RELAX steps so that the copies
# decorrelate (their velocity fluctuations forget each other within ~1 tau0; 10 tau0 by default),
# and commit the result as inputs/states/DST.data.gz with the step count SRC's + RELAX. The base
# of the tiled state repeats with the small base's period (a difference to a new 40 x 40 base).
#   bench/validation/replicate_state.sh SRC DST THETA [N] [RELAX]
# The pile's h (for chute.in's -var h, checked against the state's grains) is read from SRC's name
# (t23h10: h 10), or given as H=... .
# DST must be a new name: a state of inputs/states is never replaced (remove it first to make it
# anew); it is written under .part names and renamed once whole, so a failed or killed run
# leaves no half state.
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
[ $# -ge 3 ] && [ $# -le 5 ] ||
  { echo "usage: bench/validation/replicate_state.sh SRC DST THETA [N] [RELAX]" >&2; exit 1; }
src=$1 dst=$2 theta=$3 n=${4:-2} relax=${5:-100000}
states=$here/inputs/states
plain_name src SRC  # (bench/resume.sh: a state's name in inputs/states)
plain_name dst DST
for f in "$states/$src.data.gz" "$states/$src.steps"; do
  [ -f "$f" ] || { echo "replicate_state.sh: SRC $src has no $f" >&2; exit 2; }
done
for f in "$states/$dst.data.gz" "$states/$dst.steps"; do
  [ ! -e "$f" ] || { echo "replicate_state.sh: $f exists: DST must be a new state (remove it first to make it anew)" >&2; exit 2; }
done
h=${H:-}
if [ -z "$h" ]; then
  [[ $src =~ h([0-9]+)$ ]] && h=${BASH_REMATCH[1]} ||
    { echo "replicate_state.sh: SRC $src's name does not end in its h (as t23h10): give H=..." >&2; exit 2; }
fi
step_count relax RELAX 0  # (bench/resume.sh)
runs=$runs_root/$dst
mkdir -p "$runs"
cd "$runs"
private_copies
# N, THETA, H and RELAX are checked by chute.in itself (replicate a whole number, at most 10^8 grains)
"$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var start "$states/$src.data.gz" \
  -var replicate "$n" -var theta "$theta" -var h "$h" -var run "$relax" -var thermo 10000 -var out relax \
  -log log.relax -screen none
write_whole "$states/$dst.data.gz" gzip -c relax.data  # (bench/lib.sh: whole or not at all)
write_whole "$states/$dst.steps" echo $(( $(cat "$states/$src.steps") + relax ))
echo "replicate_state.sh: $dst from $src x $n x $n, $relax relaxation steps"
