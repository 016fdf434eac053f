#!/usr/bin/env python3
"""Issue #12's registered "same state" test (docs/benchmarks.md, "The h = 40 row, registered
before it runs"): a protocol's last three replicas against the reference column's, quantity by
quantity. Same: |mean_A - mean_B| <= 2 sqrt(se_A^2 + se_B^2), se the standard error across each
one's replicas (s/sqrt(3), `fitcorr table ... --replicas --format json`). Quantities: phi_bulk,
<v_x>, gamma-dot, each <(u^inst)^2> and lambda_yy(eps = 0.1). Exit 0 if every one is the same,
1 if not, 2 on bad input.

  same_state.py PROTOCOL_REPLICAS.json REFERENCE_REPLICAS.json
"""
import json
import math
import sys

QUANTITIES = [("phi_bulk", "phi_bulk"), ("vx", "<v_x>"), ("gammadot", "gamma-dot"),
              ("u2ix", "<(u_x^inst)^2>"), ("u2iy", "<(u_y^inst)^2>"),
              ("u2iz", "<(u_z^inst)^2>"), ("lambda_yy", "lambda_yy(eps=0.1)")]


def load(path):
    with open(path) as f:
        r = json.load(f)
    if r.get("n") != 3:
        raise ValueError(f"{path}: {r.get('n')} replicas, the registration takes three")
    return r["quantities"]


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    try:
        a, b = load(argv[1]), load(argv[2])
        rows, same = [], True
        for key, label in QUANTITIES:
            qa, qb = a[key], b[key]
            diff = qa["mean"] - qb["mean"]
            bound = 2 * math.hypot(qa["se_replicas"], qb["se_replicas"])
            ok = abs(diff) <= bound
            same = same and ok
            rows.append(f"| {label} | {qa['mean']:.4g} ± {qa['se_replicas']:.2g} | "
                        f"{qb['mean']:.4g} ± {qb['se_replicas']:.2g} | {diff:+.3g} | {bound:.3g} | "
                        f"{'same' if ok else 'differs'} |")
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"same_state.py: {e}", file=sys.stderr)
        return 2
    print("| quantity | protocol | reference | difference | 2 combined SE | |")
    print("|---|---|---|---|---|---|")
    print("\n".join(rows))
    print(f"\nthe same state: {'yes' if same else 'no'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
