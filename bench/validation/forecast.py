#!/usr/bin/env python3
"""When a relaxing column would pass the registered stationarity criterion: a forecast, never a
verdict (docs/validation.md, "Pre-registration", item 7; the verdict is stationarity.py's).

Each pile quantity of fix chute/base's thermo (h, <v_x>, KE per grain) over the last FIT steps is
fitted by a level and one exponential, q(t) = level + amplitude * exp(-(t - t_last) / tau) (tau
on a log grid, level and amplitude by least squares at each). The fitted curves, free of noise,
are then judged by stationarity.py's own rule (its window and its 10 block means) at every
EVERY steps after the last one: the first end step at which every |drift| is below 1 % is the
forecast. It says when the relaxation the logs show has died out, not when the noise allows a
verdict, and a relaxation slower than the fit window can see is not in it.

  forecast.py [--fit STEPS] [--span STEPS] [--until STEPS] [--at STEPS] [--upto STEPS]
              [--json OUT] LOG [LOG ...]
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from stationarity import (BLOCKS, COLUMNS, LIMIT, drift, print_json, run_main,  # noqa: E402
                          thermo_rows, window_steps)

SAMPLE = 10000  # fix chute/base's thermo interval in the columns' logs
MAX_STEP = 1e8  # the furthest end step looked at: 8x a column's 12 chunks


def fit_exponential(t, q, t_last):
    """Least-squares level + amplitude * exp(-(t - t_last) / tau) over a log grid of tau; a tau
    at the grid's end means the data show no time scale within it."""
    t = np.asarray(t, float)
    q = np.asarray(q, float)
    best = None
    for tau in np.geomspace(1e4, 1e9, 601):
        basis = np.column_stack([np.ones_like(t), np.exp(-(t - t_last) / tau)])
        coef, *_ = np.linalg.lstsq(basis, q, rcond=None)
        sse = float(np.sum((basis @ coef - q) ** 2))
        if best is None or sse < best[0]:
            best = (sse, float(tau), float(coef[0]), float(coef[1]))
    sse, tau, level, amplitude = best
    return {"level": level, "amplitude": amplitude, "tau": tau,
            "rms_residual": math.sqrt(sse / len(t))}


def curve(fit, steps, t_last):
    return [fit["level"] + fit["amplitude"] * math.exp(-(s - t_last) / fit["tau"]) for s in steps]


def judged_drifts(fits, first, end, t_last, span):
    """stationarity.py's drifts of the fitted curves over the window that ends at END."""
    start = end - window_steps(first, end, span)
    steps = list(range(int(math.ceil(start / SAMPLE)) * SAMPLE, int(end) + 1, SAMPLE))
    return {name: drift(steps, curve(f, steps, t_last))[0] for name, f in fits.items()}


def forecast(paths, fit_steps=3e6, span=3e6, until=3e7, every=1e5, upto=None, at=()):
    rows = [r for r in thermo_rows(paths) if upto is None or r[0] <= upto]
    if len(rows) < 2 * BLOCKS:
        raise SystemExit("forecast.py: too few thermo rows")
    first, last = rows[0][0], rows[-1][0]
    sel = [r for r in rows if r[0] >= last - fit_steps]
    if len(sel) < 2 * BLOCKS:
        raise SystemExit(f"forecast.py: --fit {fit_steps:g} holds {len(sel)} thermo rows, "
                         f"fewer than {2 * BLOCKS}")
    fits = {name: fit_exponential([r[0] for r in sel], [r[col] for r in sel], last)
            for name, col in COLUMNS.items()}
    out = {"first_step": int(first), "last_step": int(last), "fit_steps": int(last - sel[0][0]),
           "fits": fits, "stationary_at": None}
    end = last
    while end <= until:
        d = judged_drifts(fits, first, end, last, span)
        if all(abs(v) < LIMIT for v in d.values()):
            out["stationary_at"] = int(end)
            out["drifts_then"] = d
            break
        end += every
    out["drifts_now"] = judged_drifts(fits, first, last, last, span)
    for end in at:
        if end <= first:
            raise SystemExit(f"forecast.py: --at {end:g} is not after the logs' first step {first:g}")
        out.setdefault("drifts_at", {})[str(int(end))] = judged_drifts(fits, first, end, last, span)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fit", type=float, default=3e6, help="steps fitted (the last ones)")
    ap.add_argument("--span", type=float, default=3e6,
                    help="the replicas' span (column.sh: 3 chunks, 3e6)")
    ap.add_argument("--until", type=float, default=3e7, help="the last end step looked at")
    ap.add_argument("--at", type=float, action="append", default=[],
                    help="also give the fitted curves' drifts at this end step (e.g. 1.2e7)")
    ap.add_argument("--upto", type=float,
                    help="read the logs only up to this step (a forecast as it was made then)")
    ap.add_argument("--json")
    ap.add_argument("logs", nargs="+")
    a = ap.parse_args()
    # bounded before use: each end step looked at builds its window's steps (a span or an until
    # of 1e30 was a hang or a MemoryError, a nan or inf --at a traceback)
    if not 0 < a.until <= MAX_STEP:
        ap.error(f"--until: STEPS must be in (0, {MAX_STEP:.0e}]")
    if not 0 <= a.span <= a.until:
        ap.error("--span: STEPS must be from 0 to --until")
    if not a.fit > 0:
        ap.error("--fit: STEPS must be positive")
    if a.upto is not None and not 0 <= a.upto <= MAX_STEP:
        ap.error(f"--upto: STEPS must be in [0, {MAX_STEP:.0e}]")
    for end in a.at:
        if not 0 < end <= a.until:
            ap.error(f"--at: {end:g} is not a step in (0, --until]")
    out = forecast(a.logs, a.fit, a.span, a.until, upto=a.upto, at=a.at)
    print_json(out, a.json)
    return 0


if __name__ == "__main__":
    run_main(main, "forecast.py")
