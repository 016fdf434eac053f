#!/usr/bin/env bash
# bench/validation/correlation_time.py on made-up thermo logs: an AR(1) pile speed (each sample
# 0.8 times the last plus noise, one sample every 10^4 steps) has the integrated time
# (1 + 0.8) / (2 (1 - 0.8)) = 4.5 samples = 45 000 steps, and a linear trend laid over it is
# removed before the autocorrelation; white noise has 0.5 sample. A window of a few rows and a
# flat pile are refused.
#   correlation_time.sh REPO
set -euo pipefail
repo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 - "$repo/bench/validation/correlation_time.py" "$tmp" << 'EOF2'
import json, subprocess, sys
import numpy as np

tool, tmp = sys.argv[1], sys.argv[2]
rng = np.random.default_rng(11)


def write(path, phi, trend):
    x, n = 0.0, 40000
    with open(path, "w") as f:
        f.write("Step Atoms f_scene[1] f_scene[2] f_scene[3] f_scene[4] f_scene[5] f_scene[6]\n")
        for i in range(n):
            x = phi * x + rng.standard_normal()
            f.write(f"{i * 10000} 17889 41 17433 {10 + 0.01 * x + trend * i / n:.8f} 0 "
                    f"{50 + 0.05 * x:.8f} 0\n")


def run(path):
    return json.loads(subprocess.run([sys.executable, tool, "--window", "1e12", path], check=True,
                                     capture_output=True, text=True).stdout)


write(f"{tmp}/ar.log", 0.8, 0.5)
write(f"{tmp}/white.log", 0.0, 0.0)
ar, white = run(f"{tmp}/ar.log"), run(f"{tmp}/white.log")
for q in ("vx", "ke"):
    assert abs(ar[q]["tau_int_steps"] / 45000 - 1) < 0.15, ar
    assert abs(white[q]["tau_int_steps"] / 5000 - 1) < 0.3, white
# a window of a few rows, or a pile that does not change, is refused with a message, not a time
# from a handful of samples or numpy's SVD error
with open(f"{tmp}/flat.log", "w") as f:
    f.write("Step Atoms f_scene[1] f_scene[2] f_scene[3] f_scene[4] f_scene[5] f_scene[6]\n")
    f.writelines(f"{i * 10000} 17889 41 17433 10 0 50 0\n" for i in range(100))
for args, word in [(["--window", "1", f"{tmp}/ar.log"], "--window"),
                   (["--window", "1e5", f"{tmp}/ar.log"], "--window"),
                   ([f"{tmp}/flat.log"], "does not change")]:
    r = subprocess.run([sys.executable, tool, *args], capture_output=True, text=True)
    assert r.returncode != 0 and word in r.stderr and "Traceback" not in r.stderr, (args, r)
print(f"PASS: tau_int {ar['vx']['tau_int_steps']:.0f} steps (45000), white "
      f"{white['vx']['tau_int_steps']:.0f} (5000)")
EOF2
