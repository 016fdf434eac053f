#!/usr/bin/env bash
# The quick start's lines (docs/quickstart.md, extracted from the page) appended to LAMMPS's own
# bench/in.chute, run for 1000 steps: the run file must hold its blocks and fitcorr must fit it.
#   quickstart.sh REPO LMP PLUGIN FITCORR LAMMPS_SOURCE_DIR
set -euo pipefail
repo=$1 lmp=$2 plugin=$3 fitcorr=$4 lammps=$5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
cp "$lammps/bench/data.chute" .
awk '/^```lammps$/ { on = 1; next } /^```$/ { on = 0 } on' "$repo/docs/quickstart.md" |
  sed "s|build/chuteplugin.so|$plugin|" > snippet.in
[ "$(wc -l < snippet.in)" -ge 4 ] || { echo "FAIL: no lammps block in docs/quickstart.md"; exit 1; }
# bench/in.chute up to its run, the snippet, then our run
sed '/^run/d' "$lammps/bench/in.chute" > in.quick
cat snippet.in >> in.quick
echo "run 2000" >> in.quick
"$lmp" -in in.quick -log log.quick -screen none
"$fitcorr" fit run.h5 --format json --bootstrap 0 > fit.json
blocks=$(/usr/bin/python3 -c 'import json; print(json.load(open("fit.json"))["blocks"])')
[ "$blocks" -eq 2 ] || { echo "FAIL: $blocks blocks, expected 2 (2000 steps / (100 x 10))"; exit 1; }
echo "PASS: the quick start's lines run on bench/in.chute; fitcorr fitted $blocks blocks"
