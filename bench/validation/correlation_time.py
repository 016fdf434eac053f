#!/usr/bin/env python3
"""The pile's correlation time in a column's last window: are its replicas, 10^6 steps apart
(registration item 8), separated by more than the flow's correlation time (issue #11, item 4)?

From fix chute/base's thermo (the pile's <v_x> and KE per grain, every 10^4 steps) over the last
WINDOW steps, a linear trend removed: the autocorrelation function, its integrated time
tau_int = 1/2 + sum of rho(k) up to Sokal's window (the least M with M >= 5 tau_int(M)), so that
the variance of a mean over T steps is 2 tau_int / T of the samples' variance, and the lag of
the function's first zero. Fluctuations slower than the window are only partly seen by it.

  correlation_time.py [--window STEPS] [--json OUT] LOG [LOG ...]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from stationarity import COLUMNS, print_json, run_main, thermo_rows  # noqa: E402

MIN_ROWS = 40  # thermo rows in the window: Sokal's sum runs to a quarter of them


def autocorrelation(x):
    x = np.asarray(x, float)
    k = np.arange(len(x))
    x = x - np.polyval(np.polyfit(k, x, 1), k)
    f = np.fft.rfft(x, 2 * len(x))
    acf = np.fft.irfft(f * np.conj(f))[: len(x)]
    return acf / acf[0]


def integrated_time(acf):
    """tau_int in samples, and the window M it was summed to (Sokal)."""
    tau = 0.5
    for m in range(1, len(acf) // 4):
        tau = 0.5 + float(np.sum(acf[1 : m + 1]))
        if m >= 5 * tau:
            return tau, m
    return tau, len(acf) // 4 - 1


def correlation_times(paths, window=3e6):
    rows = thermo_rows(paths)
    if not rows:
        raise SystemExit("correlation_time.py: too few thermo rows")
    last = rows[-1][0]
    sel = [r for r in rows if r[0] >= last - window]
    if len(sel) < MIN_ROWS:  # fewer gave a time from a handful of samples, or numpy's SVD error
        raise SystemExit(f"correlation_time.py: --window {window:g} holds {len(sel)} thermo rows, "
                         f"fewer than {MIN_ROWS}")
    steps = np.array([r[0] for r in sel])
    dt = float(np.median(np.diff(steps)))
    out = {"last_step": int(last), "window_steps": int(steps[-1] - steps[0]), "sample_steps": dt}
    for name in ("vx", "ke"):
        values = [r[COLUMNS[name]] for r in sel]
        if np.ptp(values) == 0:
            raise SystemExit(f"correlation_time.py: the pile's {name} does not change in the window")
        acf = autocorrelation(values)
        tau, m = integrated_time(acf)
        negative = np.nonzero(acf < 0)[0]
        out[name] = {"tau_int_steps": tau * dt, "summed_to_steps": m * dt,
                     "first_zero_steps": float(negative[0] * dt) if len(negative) else None}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--window", type=float, default=3e6, help="the last steps read")
    ap.add_argument("--json")
    ap.add_argument("logs", nargs="+")
    a = ap.parse_args()
    if not a.window > 0:
        ap.error("--window must be positive")
    print_json(correlation_times(a.logs, a.window), a.json)
    return 0


if __name__ == "__main__":
    run_main(main, "correlation_time.py")
