#!/usr/bin/env python3
"""What a session reports of a column (docs/validation.md, the status table): its verdict and
drifts (verdict.json: the registered rule's, stationarity.py), the pile's <v_x> in 2.5e5-step
means since SINCE, the forecast (forecast.py: never a verdict), and the layer's values in the
replicas asked for (fitcorr table: for information only).

  bench/validation/column_status.py DIR SINCE [REP ...]

DIR: a column's run folder ($CHUTECORR_RUNS/columns/NAME) or its archive
(bench/validation/logs/columns/NAME); SINCE a step (7e6); REP a replica's run file in DIR (rep7).
fitcorr is $CHUTECORR_BUILD/fitcorr (default: the tree's build/).
"""
import glob
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def column_logs(folder):
    """The logs in column.sh's order: each chunk's replica, the chunk, its resumed parts."""
    logs = []
    for k in range(1000):
        for name in (f"log.rep{k}", f"log.chunk{k}"):
            if os.path.isfile(os.path.join(folder, name)):
                logs.append(name)
        logs += sorted(os.path.basename(f) for f in
                       glob.glob(os.path.join(folder, f"log.chunk{k}.resume*")))
    return logs


def output(command, folder=None):
    """A tool's standard output; its failure is said with its own message (no traceback)."""
    name = os.path.basename(command[1] if command[0] == sys.executable else command[0])
    try:
        done = subprocess.run(command, cwd=folder, capture_output=True, text=True)
    except OSError as e:  # fitcorr not built, or not where CHUTECORR_BUILD says
        sys.exit(f"column_status.py: cannot run {command[0]}: {e.strerror}")
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["(no message)"])[-1]
        sys.exit(f"column_status.py: {name} failed (exit {done.returncode}): {last}")
    return done.stdout


def tool(script, *args, folder):
    return json.loads(output([sys.executable, os.path.join(HERE, script), *args], folder))


def main(folder, since, replicas):
    if not os.path.isfile(os.path.join(folder, "verdict.json")):
        sys.exit(f"column_status.py: {folder} has no verdict.json (no finished chunk)")
    try:
        with open(os.path.join(folder, "verdict.json")) as f:
            v = json.load(f)
        drifts = ", ".join(f"{k} {100 * v[k]['drift']:+.2f} ± {100 * v[k]['drift_se']:.2f} %"
                           for k in ("vx", "ke", "h"))
        float(v["last_step"]), v["verdict"], v["window_steps"]
    except (OSError, ValueError, KeyError, TypeError) as e:  # cut, or not stationarity.py's
        sys.exit(f"column_status.py: {folder}/verdict.json is not a verdict of stationarity.py: "
                 f"{type(e).__name__} {e}")
    print(f"verdict at {v['last_step']:.3g}: {v['verdict']} over the last "
          f"{v['window_steps']:.3g} steps: {drifts}")
    logs = column_logs(folder)
    means = tool("stationarity.py", "--means", "2.5e5", "--since", since, *logs, folder=folder)
    if not means:  # a SINCE at or beyond the column's last step: nothing to show is said
        sys.exit(f"column_status.py: no 2.5e5-step mean of the logs ends after SINCE {since} "
                 f"(verdict.json's last step: {v['last_step']:.6g}; a SINCE beyond it, or logs "
                 f"that end before it)")
    shown = ", ".join(f"{m['vx']:.2f}" + ("" if m["rows"] == 25 else f" ({m['rows']} rows)")
                      for m in means)
    print(f"<v_x> in 2.5e5-step means since {since}: {shown}"
          + (f" | KE at the last: {means[-1]['ke']:.1f}" if means else ""))
    fc = tool("forecast.py", "--upto", str(int(v["last_step"])), "--at", "1.2e7", *logs,
              folder=folder)
    fits, at = fc["fits"], fc["drifts_at"]["12000000"]
    print(f"forecast from {fc['last_step']:.3g} (not a verdict): level {fits['vx']['level']:.3g}, "
          f"time {fits['vx']['tau']:.2g} steps (KE {fits['ke']['tau']:.2g}), the rule met at "
          f"{fc['stationary_at']}; at 1.2e7 the fitted drifts: <v_x> {100 * at['vx']:+.2f} %, "
          f"KE {100 * at['ke']:+.2f} %")
    build = os.environ.get("CHUTECORR_BUILD", os.path.join(HERE, "..", "..", "build"))
    missing = []
    for rep in replicas:
        run = os.path.join(folder, rep + ".h5")
        if not os.path.isfile(run):
            missing.append(f"{rep}: no run file {run}")
            continue
        column = json.loads(output([os.path.join(build, "fitcorr"), "table", run, "--format",
                                    "json"]))
        column = column[0] if isinstance(column, list) else column

        def value(key):
            x = column.get(key)
            x = x.get("value") if isinstance(x, dict) else x
            return x[0] if isinstance(x, list) else x
        shown = ", ".join(f"{k} {value(k):.4g}" for k in
                          ("vx", "gammadot", "lambda_yy", "u2_inst", "phi_bulk")
                          if value(k) is not None)
        print(f"{rep} (for information): {shown}")
    # a replica asked for and not there is an error, said after what could be shown
    if missing:
        sys.exit("column_status.py: " + "; ".join(missing))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    try:
        step = float(sys.argv[2])
    except ValueError:
        step = math.nan
    # a step: finite and not negative (nan and inf were stationarity.py's traceback)
    if not (math.isfinite(step) and step >= 0):
        sys.exit(f"column_status.py: SINCE must be a step (a number >= 0), got '{sys.argv[2]}'")
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
