#!/usr/bin/env python3
"""Move an equilibrated state onto another base (the pre-registered protocol of
docs/validation.md, "Pre-registration"): drop the state's base grains (type 2), keep its
N_FLOW lowest flowing grains (the topmost go: the paper's totals count the base), shift them in z
so that the lowest sits one diameter above the highest centre of the new base, and write a LAMMPS
data file without a base. fix chute/base ... bfile then lays the new base under it; velocities and
spins are kept, so the flow goes on from where it was.

  rebase_state.py STATE.data[.gz] BASE.data N_FLOW OUT.data
"""
import gzip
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
    flowing = [a for a in body["Atoms"] if a[1] == "1"]
    if len(flowing) < n_flow:
        sys.exit(f"rebase_state.py: {state} has {len(flowing)} flowing grains, fewer than {n_flow}")
    flowing.sort(key=lambda a: float(a[6]))
    kept = flowing[:n_flow]
    _, bbody = sections(lines_of(base))
    base_top = max(float(a[6]) for a in bbody["Atoms"] if a[1] == "2")
    shift = base_top + 1.0 - float(kept[0][6])
    ids = {a[0] for a in kept}
    zlo = zhi = None
    for line in head:
        if line.endswith("zlo zhi"):
            zlo, zhi = (float(v) for v in line.split()[:2])
    top = max(float(a[6]) for a in kept) + shift
    zhi = max(zhi, top + 2.0)
    with open(out, "w") as f:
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
    print(f"rebase_state.py: {out}: {n_flow} of {len(flowing)} flowing grains, "
          f"z shifted by {shift:+.4f} (new base top {base_top:.4f})")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4])
