#!/usr/bin/env python3
"""Move an equilibrated state onto another base (the pre-registered protocol of
docs/validation.md, "Pre-registration"): drop the state's base grains (type 2), keep its
N_FLOW lowest flowing grains (the topmost go: the paper's totals count the base), shift them in z
so that the lowest sits one diameter above the highest centre of the new base, and write a LAMMPS
data file without a base. fix chute/base ... bfile then lays the new base under it; velocities and
spins are kept, so the flow goes on from where it was.

  rebase_state.py STATE.data[.gz] BASE.data N_FLOW OUT.data

OUT is written under OUT.part and renamed when complete (a killed run leaves no half state under
its name, which column.sh would take as made); an OUT that is STATE or BASE is refused.
"""
import gzip
import os
import sys


def lines_of(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        return f.read().split("\n")


def sections(lines):
    """Header lines, and the body lines of each section by name."""
    head, body, name = [], {}, None
    for line in lines:
        word = line.split("#")[0].strip()
        if word in ("Atoms", "Velocities"):
            name = word
            body[name] = []
            continue
        if name is None:
            head.append(line)
        elif line.strip():
            body[name].append(line.split())
    return head, body


def main(state, base, n_flow, out):
    head, body = sections(lines_of(state))
    if "Atoms" not in body:
        sys.exit(f"rebase_state.py: {state} has no Atoms section")
    flowing = [a for a in body["Atoms"] if a[1] == "1"]
    if len(flowing) < n_flow:
        sys.exit(f"rebase_state.py: {state} has {len(flowing)} flowing grains, fewer than {n_flow}")
    flowing.sort(key=lambda a: float(a[6]))
    kept = flowing[:n_flow]
    _, bbody = sections(lines_of(base))
    base_z = [float(a[6]) for a in bbody.get("Atoms", []) if a[1] == "2"]
    if not base_z:
        sys.exit(f"rebase_state.py: {base} has no base grains (type 2)")
    base_top = max(base_z)
    shift = base_top + 1.0 - float(kept[0][6])
    ids = {a[0] for a in kept}
    zlo = zhi = None
    for line in head:
        if line.endswith("zlo zhi"):
            zlo, zhi = (float(v) for v in line.split()[:2])
    if zhi is None:
        sys.exit(f"rebase_state.py: {state} has no 'zlo zhi' line")
    top = max(float(a[6]) for a in kept) + shift
    zhi = max(zhi, top + 2.0)
    part = out + ".part"
    try:
        write_state(part, state, base, n_flow, shift, head, kept, ids, body, zlo, zhi)
    except BaseException:
        # a failed write (a full disk) or an interrupt leaves no part file behind
        if os.path.exists(part):
            os.remove(part)
        raise
    os.replace(part, out)
    print(f"rebase_state.py: {out}: {n_flow} of {len(flowing)} flowing grains, "
          f"z shifted by {shift:+.4f} (new base top {base_top:.4f})")


def write_state(part, state, base, n_flow, shift, head, kept, ids, body, zlo, zhi):
    with open(part, "w") as f:
        f.write(f"rebase_state.py: {n_flow} flowing grains of {state} shifted by {shift:.6f} "
                f"for the base of {base}\n\n{n_flow} atoms\n2 atom types\n\n")
        for line in head:
            if line.endswith("xlo xhi") or line.endswith("ylo yhi"):
                f.write(line + "\n")
        f.write(f"{zlo} {zhi} zlo zhi\n\nAtoms # sphere\n\n")
        for a in kept:
            a = list(a)
            a[6] = repr(float(a[6]) + shift)
            f.write(" ".join(a) + "\n")
        f.write("\nVelocities\n\n")
        for v in body.get("Velocities", []):
            if v[0] in ids:
                f.write(" ".join(v) + "\n")


def same_file(a, b):
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.realpath(a) == os.path.realpath(b)


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    state, base, n_flow, out = sys.argv[1:]
    if not (n_flow.isdigit() and int(n_flow) > 0):
        sys.exit(f"rebase_state.py: N_FLOW must be a whole number > 0, got '{n_flow}'")
    for given in (state, base):
        if same_file(out, given):  # the state was replaced by its own rebased part
            sys.exit(f"rebase_state.py: OUT {out} is the input {given}; it would be replaced")
    try:
        main(state, base, int(n_flow), out)
    except OSError as e:
        sys.exit(f"rebase_state.py: cannot read or write {e.filename}: {e.strerror}")
    except (IndexError, ValueError, EOFError) as e:  # a line of the wrong form, a cut gzip
        sys.exit(f"rebase_state.py: {state} or {base} is not a data file of atom_style sphere ({e})")
