#!/usr/bin/env python3
"""The pre-registered stationarity verdict (docs/validation.md, "Pre-registration", item 6) from
the thermo output of fix chute/base in LAMMPS logs, read in the order given (one continuing run).

The window is the last max(2e6 steps, 20 % of the steps since the start of the column, SPAN)
steps, SPAN being the span of the production replicas. For each pile quantity - the height h
(the pile's phi is N / (A h), so its drift is minus h's), <v_x> and the kinetic energy per grain -
the window is cut into 10 blocks; a least-squares line through the block means gives the drift
over the window relative to the window's mean, and its standard error from the residuals.
Verdict: "stationary" if every |drift| < 1 %; "relaxing" if one |drift| >= 1 % and exceeds two
standard errors; else "unknown".

  stationarity.py [--span STEPS] [--json OUT] LOG [LOG ...]
  stationarity.py --first-stationary LOG [LOG ...]   the first end step it would have said so
  stationarity.py --means EVERY [--since STEP] LOG [LOG ...]
      the pile's means over blocks of EVERY steps (end - EVERY, end], end a multiple of EVERY
      after STEP, with the number of thermo rows in each (a block part-logged has fewer)
"""
import argparse
import json
import math
import sys

COLUMNS = {"h": 2, "vx": 4, "ke": 6}  # thermo: step atoms f_scene[1] f_scene[2] f_scene[3] .. [5]
LIMIT = 0.01
BLOCKS = 10


def thermo_rows(paths):
    rows = {}
    for path in paths:
        on = False
        with open(path) as f:
            for line in f:
                w = line.split()
                if w and w[0] == "Step":
                    on = True
                    continue
                if w and w[0] == "Loop":
                    on = False
                    continue
                if not on or len(w) < 8 or not w[0].isdigit():
                    continue  # WARNING lines and the like inside thermo output
                try:
                    rows[int(w[0])] = [float(v) for v in w]
                except ValueError:
                    continue
    return [rows[s] for s in sorted(rows)]


def drift(steps, values):
    n = len(steps) // BLOCKS
    t, m = [], []
    for b in range(BLOCKS):
        s = slice(b * n, (b + 1) * n)
        t.append(sum(steps[s]) / n)
        m.append(sum(values[s]) / n)
    tbar, mbar = sum(t) / BLOCKS, sum(m) / BLOCKS
    stt = sum((x - tbar) ** 2 for x in t)
    slope = sum((x - tbar) * (y - mbar) for x, y in zip(t, m)) / stt
    res = [y - (mbar + slope * (x - tbar)) for x, y in zip(t, m)]
    se = math.sqrt(sum(r * r for r in res) / (BLOCKS - 2) / stt)
    width = steps[-1] - steps[0]
    return slope * width / mbar, se * width / abs(mbar), mbar


def verdict(paths, span=0):
    return verdict_of_rows(thermo_rows(paths), span)


def first_stationary(paths, every=100000, span=0):
    """The first end step (on a grid of EVERY steps from 2e6) at which the verdict over the rows
    up to it would have said stationary, or None."""
    rows = thermo_rows(paths)
    if len(rows) < 2 * BLOCKS:
        raise SystemExit("stationarity.py: too few thermo rows")
    for end in range(2000000, int(rows[-1][0]) + 1, every):
        if verdict_of_rows([r for r in rows if r[0] <= end], span)["verdict"] == "stationary":
            return end
    return None


def window_steps(first, last, span=0):
    """The registered window ending at LAST: max(2e6 steps, 20 % of the run, the replicas' span)."""
    return max(2e6, 0.2 * (last - first), span)


def verdict_of_rows(rows, span=0):
    if len(rows) < 2 * BLOCKS:
        return {"verdict": "unknown", "reason": "too few thermo rows"}
    first, last = rows[0][0], rows[-1][0]
    window = window_steps(first, last, span)
    if last - first < window:
        return {"verdict": "unknown", "reason": f"{last - first:.0f} steps, window {window:.0f}",
                "steps": last - first}
    sel = [r for r in rows if r[0] >= last - window]
    out = {"window_steps": int(window), "first_step": int(first), "last_step": int(last)}
    worst = "stationary"
    for name, col in COLUMNS.items():
        d, se, mean = drift([r[0] for r in sel], [r[col] for r in sel])
        out[name] = {"mean": mean, "drift": d, "drift_se": se}
        if abs(d) >= LIMIT:
            worst = "relaxing" if abs(d) > 2 * se else ("unknown" if worst == "stationary" else worst)
    out["verdict"] = worst
    return out


def block_means(rows, every, since=0):
    """The means of each pile quantity over the rows in (end - EVERY, end], for each end that is a
    multiple of EVERY above SINCE and at most the last row's step; "rows" is how many rows each
    mean is of, so that a block the logs hold only a part of shows itself."""
    blocks = {}
    for r in rows:
        end = -(-int(r[0]) // every) * every  # the multiple of EVERY at or above the row's step
        if end > since and end <= rows[-1][0]:
            blocks.setdefault(end, []).append(r)
    out = []
    for end in sorted(blocks):
        block = {"end": end, "rows": len(blocks[end])}
        for name, col in COLUMNS.items():
            block[name] = sum(r[col] for r in blocks[end]) / len(blocks[end])
        out.append(block)
    return out


def print_json(obj, path=None):
    """Prints OBJ as JSON, and writes it to PATH too if one is given."""
    text = json.dumps(obj, indent=1)
    if path:
        with open(path, "w") as f:
            f.write(text + "\n")
    print(text)


def run_main(main, prog):
    """sys.exit(main()); a log that is missing or unreadable is said, not a traceback."""
    try:
        sys.exit(main())
    except OSError as e:
        print(f"{prog}: cannot read {e.filename}: {e.strerror}", file=sys.stderr)
        sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--span", type=float, default=0)
    ap.add_argument("--json")
    ap.add_argument("--first-stationary", action="store_true",
                    help="print the first end step (every 1e5 from 2e6) with a stationary verdict")
    ap.add_argument("--means", type=float, metavar="EVERY",
                    help="print the pile's block means over EVERY steps instead of the verdict")
    ap.add_argument("--since", type=float, help="with --means: blocks ending after STEP")
    ap.add_argument("logs", nargs="+")
    a = ap.parse_args()
    # an option the chosen output does not use is a usage error, not ignored without a word
    if a.means is None and a.since is not None:
        ap.error("--since: only with --means")
    if a.means is not None and (a.span or a.json or a.first_stationary):
        ap.error("--means: not with --span, --json or --first-stationary")
    if not (math.isfinite(a.span) and a.span >= 0):
        ap.error("--span: STEPS must be a finite number >= 0")  # max() would drop a nan unseen
    if a.first_stationary and a.json:
        ap.error("--json: not with --first-stationary")
    if a.means is not None:
        a.since = 0 if a.since is None else a.since
        if not (math.isfinite(a.means) and a.means >= 1 and a.means == int(a.means)):
            ap.error("--means: EVERY must be a whole, positive number of steps")
        if not math.isfinite(a.since):
            ap.error("--since: STEP must be a finite number")
        print_json(block_means(thermo_rows(a.logs), int(a.means), a.since))
        return 0
    if a.first_stationary:
        first = first_stationary(a.logs, span=a.span)
        print(first if first is not None else "none")
        return 0
    print_json(verdict(a.logs, a.span), a.json)
    return 0


if __name__ == "__main__":
    run_main(main, "stationarity.py")
