#!/usr/bin/env bash
# bench/validation/forecast.py on a made-up column whose pile relaxes as one exponential
# (<v_x> = 10 - 3 exp(-t / 2e6), KE = 50 - 20 exp(-t / 2.5e6), h flat, a little noise) to 5e6
# steps: the fit finds the time scale and the level, and the forecast is the first end step at
# which the registered rule, applied here by a separate computation of the noise-free curves
# (numpy's polyfit through 10 block means of each window), gives every |drift| below 1 %.
# A flat pile is forecast stationary at its last step. Out-of-bounds options are refused by name.
#   forecast.sh REPO
set -euo pipefail
repo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 - "$repo/bench/validation/forecast.py" "$tmp" << 'EOF'
import json, subprocess, sys
import numpy as np

tool, tmp = sys.argv[1], sys.argv[2]
rng = np.random.default_rng(7)
vx = lambda t: 10 - 3 * np.exp(-t / 2e6)
ke = lambda t: 50 - 20 * np.exp(-t / 2.5e6)


def write(path, fv, fke):
    with open(path, "w") as f:
        f.write("Step Atoms f_scene[1] f_scene[2] f_scene[3] f_scene[4] f_scene[5] f_scene[6]\n")
        for s in range(0, 5000001, 10000):
            f.write(f"{s} 17889 {41 + 1e-4 * rng.standard_normal():.6f} 17433 "
                    f"{fv(s) * (1 + 1e-5 * rng.standard_normal()):.8f} 0 {fke(s):.8f} 0\n")
        f.write("Loop time of 1 on 1 procs\n")


write(f"{tmp}/relax.log", vx, ke)
write(f"{tmp}/flat.log", lambda s: 10.0, lambda s: 50.0)


def rule(f, end, first=0, span=3e6):
    """The registered drift of the curve f over the window ending at END, computed apart."""
    w = max(2e6, 0.2 * (end - first), span)
    s = np.arange(np.ceil((end - w) / 1e4) * 1e4, end + 1, 1e4)
    n = len(s) // 10
    t = s[: 10 * n].reshape(10, n).mean(axis=1)
    m = f(s[: 10 * n]).reshape(10, n).mean(axis=1)
    return np.polyfit(t, m, 1)[0] * (s[-1] - s[0]) / m.mean()


expect = next(e for e in np.arange(5e6, 3e7, 1e5)
              if abs(rule(vx, e)) < 0.01 and abs(rule(ke, e)) < 0.01)
out = json.loads(subprocess.run([sys.executable, tool, f"{tmp}/relax.log"], check=True,
                                capture_output=True, text=True).stdout)
fit = out["fits"]["vx"]
assert abs(fit["tau"] / 2e6 - 1) < 0.02, fit
assert abs(fit["level"] - 10) < 0.01, fit
assert abs(out["fits"]["ke"]["tau"] / 2.5e6 - 1) < 0.02, out["fits"]["ke"]
assert out["stationary_at"] is not None and abs(out["stationary_at"] - expect) <= 1e5, (out, expect)
at = json.loads(subprocess.run([sys.executable, tool, "--at", "8e6", f"{tmp}/relax.log"],
                               check=True, capture_output=True, text=True).stdout)["drifts_at"]
assert abs(at["8000000"]["vx"] - rule(vx, 8e6)) < 2e-4, (at, rule(vx, 8e6))
flat = json.loads(subprocess.run([sys.executable, tool, f"{tmp}/flat.log"], check=True,
                                 capture_output=True, text=True).stdout)
assert flat["stationary_at"] == 5000000, flat
# a step option out of its bounds is refused by name, before any window is built (a --span or
# --until of 1e30 was a hang, a nan --at a traceback)
for bad, word in [(["--until", "1e30"], "--until"), (["--span", "inf"], "--span"),
                  (["--at", "nan"], "--at"), (["--at", "-1"], "--at"), (["--upto", "nan"], "--upto"),
                  (["--fit", "nan"], "--fit"), (["--fit", "1"], "--fit")]:
    r = subprocess.run([sys.executable, tool, *bad, f"{tmp}/relax.log"], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode != 0 and word in r.stderr and "Traceback" not in r.stderr, (bad, r)
print(f"PASS: tau {fit['tau']:.3g} (2e6), level {fit['level']:.4f} (10), "
      f"stationary at {out['stationary_at']} (the rule apart: {expect:.0f})")
EOF
