#!/usr/bin/env bash
# bench/validation/rebase_state.py on a made-up state (2 base grains, 5 flowing at known heights,
# their velocities) and base (type-2 tops at z 1.2): the 3 lowest flowing grains are kept, shifted
# so that the lowest sits at 2.2 (one diameter above the base top), with their velocities alone;
# an OUT that is the state or the base (also through a link) is refused and the input left as it
# was; N_FLOW must be a whole number > 0; an unreadable input is a message, not a traceback; a
# write that fails leaves neither OUT nor OUT.part.
#   rebase_state.sh REPO
set -euo pipefail
repo=$1
tool=$repo/bench/validation/rebase_state.py
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/state.data" << 'D'
made-up state

7 atoms
2 atom types

0 20 xlo xhi
0 20 ylo yhi
-3 30 zlo zhi

Atoms # sphere

1 2 1 1.9 1 1 0.5 0 0 0
2 2 1 1.9 2 2 0.6 0 0 0
3 1 1 1.9 3 3 9.0 0 0 0
4 1 1 1.9 4 4 5.0 0 0 0
5 1 1 1.9 5 5 7.0 0 0 0
6 1 1 1.9 6 6 3.0 0 0 0
7 1 1 1.9 7 7 11.0 0 0 0

Velocities

1 0 0 0 0 0 0
2 0 0 0 0 0 0
3 3.5 0 0 0 0 0
4 4.5 0 0 0 0 0
5 5.5 0 0 0 0 0
6 6.5 0 0 0 0 0
7 7.5 0 0 0 0 0
D
cat > "$tmp/base.data" << 'D'
made-up base

2 atoms
2 atom types

0 20 xlo xhi
0 10 ylo yhi
0 5 zlo zhi

Atoms # sphere

1 2 1 1.9 1 1 1.2 0 0 0
2 2 1 1.9 2 2 0.4 0 0 0
D
/usr/bin/python3 "$tool" "$tmp/state.data" "$tmp/base.data" 3 "$tmp/out.data" > /dev/null
/usr/bin/python3 - "$tmp/out.data" << 'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
atoms = lines[lines.index("Atoms # sphere") + 2:lines.index("Velocities") - 1]
vel = [l.split() for l in lines[lines.index("Velocities") + 2:] if l.strip()]
got = {a.split()[0]: float(a.split()[6]) for a in atoms}
# kept: grains 6 (z 3), 4 (5), 5 (7); shift 1.2 + 1 - 3 = -0.8
assert got == {"6": 2.2, "4": 4.2, "5": 6.2}, got
assert sorted(v[0] for v in vel) == ["4", "5", "6"], vel
assert "3 atoms" in lines, lines[:6]
assert not any(l.endswith(".part") for l in lines)
PY
[ ! -e "$tmp/out.data.part" ] || { echo "OUT.part left behind" >&2; exit 1; }
refuse() {  # refuse WORD ARGS...
  local word=$1; shift
  if /usr/bin/python3 "$tool" "$@" > /dev/null 2> "$tmp/err"; then
    echo "rebase_state.py $* was not refused" >&2; exit 1; fi
  grep -q -- "$word" "$tmp/err" || { echo "rebase_state.py $*: no '$word' in: $(cat "$tmp/err")" >&2; exit 1; }
  ! grep -q Traceback "$tmp/err" || { echo "rebase_state.py $*: a traceback" >&2; exit 1; }
}
cp "$tmp/state.data" "$tmp/state.orig"
ln -s base.data "$tmp/base.link"
refuse "would be replaced" "$tmp/state.data" "$tmp/base.data" 3 "$tmp/state.data"
refuse "would be replaced" "$tmp/state.data" "$tmp/base.data" 3 "$tmp/base.link"
cmp "$tmp/state.data" "$tmp/state.orig"
for n in -1 0 abc 1e3; do refuse N_FLOW "$tmp/state.data" "$tmp/base.data" "$n" "$tmp/o.data"; done
refuse "fewer than 9" "$tmp/state.data" "$tmp/base.data" 9 "$tmp/o.data"
sed 's/^\([0-9]*\) 2 /\1 1 /' "$tmp/base.data" > "$tmp/nobase.data"
refuse "no base grains" "$tmp/state.data" "$tmp/nobase.data" 3 "$tmp/o.data"
refuse "cannot read" "$tmp/missing.data" "$tmp/base.data" 3 "$tmp/o.data"
[ ! -e "$tmp/o.data" ] || { echo "a refused run wrote OUT" >&2; exit 1; }
# a write that fails (a file size limit of 0 plays a full disk: with SIGXFSZ ignored, a write
# beyond it fails as one to a full disk does): a message, no OUT, no OUT.part; the message comes
# through a pipe, which the limit does not cut
if err=$( (ulimit -f 0; trap '' XFSZ; /usr/bin/python3 "$tool" "$tmp/state.data" "$tmp/base.data" 3 "$tmp/o.data") 2>&1 > /dev/null); then
  echo "a failed write ended with exit 0" >&2; exit 1; fi
[[ $err == *"cannot read or write"* ]] || { echo "no message for a failed write: $err" >&2; exit 1; }
[ ! -e "$tmp/o.data" ] && [ ! -e "$tmp/o.data.part" ] ||
  { echo "a failed write left $(ls "$tmp" | grep '^o\.')" >&2; exit 1; }
echo "rebase_state.sh: the 3 lowest grains kept at 2.2, 4.2, 6.2; its inputs never replaced"
