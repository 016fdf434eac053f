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


def tool(script, *args, folder):
    out = subprocess.run([sys.executable, os.path.join(HERE, script), *args], cwd=folder,
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def main(folder, since, replicas):
    if not os.path.isfile(os.path.join(folder, "verdict.json")):
        sys.exit(f"column_status.py: {folder} has no verdict.json (no finished chunk)")
    with open(os.path.join(folder, "verdict.json")) as f:
        v = json.load(f)
    drifts = ", ".join(f"{k} {100 * v[k]['drift']:+.2f} ± {100 * v[k]['drift_se']:.2f} %"
                       for k in ("vx", "ke", "h"))
    print(f"verdict at {v['last_step']:.3g}: {v['verdict']} over the last "
          f"{v['window_steps']:.3g} steps: {drifts}")
    logs = column_logs(folder)
    means = tool("stationarity.py", "--means", "2.5e5", "--since", since, *logs, folder=folder)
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
    for rep in replicas:
        run = os.path.join(folder, rep + ".h5")
        if not os.path.isfile(run):
            print(f"{rep}: no run file {run}")
            continue
        out = subprocess.run([os.path.join(build, "fitcorr"), "table", run, "--format", "json"],
                             check=True, capture_output=True, text=True).stdout
        column = json.loads(out)
        column = column[0] if isinstance(column, list) else column

        def value(key):
            x = column.get(key)
            x = x.get("value") if isinstance(x, dict) else x
            return x[0] if isinstance(x, list) else x
        shown = ", ".join(f"{k} {value(k):.4g}" for k in
                          ("vx", "gammadot", "lambda_yy", "u2_inst", "phi_bulk")
                          if value(k) is not None)
        print(f"{rep} (for information): {shown}")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    try:
        float(sys.argv[2])
    except ValueError:
        sys.exit(f"column_status.py: SINCE must be a step, got '{sys.argv[2]}'")
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
