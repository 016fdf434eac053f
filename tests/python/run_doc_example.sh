#!/usr/bin/env bash
# Runs the Python example of docs/run-file.md (extracted from the page itself, so the page and the
# test cannot drift apart) on a run file written by LAMMPS, against fitcorr's JSON of that file.
#   run_doc_example.sh REPO LMP PLUGIN FITCORR
set -euo pipefail
repo=$1 lmp=$2 plugin=$3 fitcorr=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
awk '/^```python$/ { on = 1; next } /^```$/ { on = 0 } on' "$repo/docs/run-file.md" > example.py
[ -s example.py ] || { echo "FAIL: no python block in docs/run-file.md"; exit 1; }
cat > in.run <<IN
plugin load $plugin
units lj
atom_style sphere
boundary p p f
lattice sc 1.0
region box block 0 6 0 6 0 10
create_box 1 box
create_atoms 1 box
pair_style zero 1.0
pair_coeff * *
comm_modify vel yes
variable vx atom 2.0+0.3*z
velocity all create 1.0 4928 dist gaussian
velocity all set NULL NULL 0.0
velocity all set v_vx NULL NULL sum yes
timestep 0.01
fix nve all nve
compute L all chute/layer every 10 lags 10 200 bulk 5 1.1
compute C all chute/corr L components all
fix H all chute/h5 10 5 run.h5 corr C
run 1000
IN
"$lmp" -in in.run -log none -screen none
"$fitcorr" fit run.h5 --format json > fit.json
# Debian's python3, which has Debian's h5py and numpy (another python3 may come first on PATH)
for lag in 0 1; do /usr/bin/python3 example.py run.h5 fit.json $lag; done
echo "PASS: the docs' h5py example agrees with fitcorr"
