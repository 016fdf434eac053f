#!/usr/bin/env python3
# Mutation probe of inputs/chute.in's variables (docs/reliability.md, session 19): a small measured
# scene (6 d x 6 d, h 3, 300 steps), each variable the script declares set in turn to NaN, inf,
# -inf, -1, 0, 0.5, 1e300, -1e300, 1e-300, 2^31, 2^63, 1e9, text or an empty word. Printed per run:
# exit code and verdict (lammps_probe.py).
#   script_mutations.py CHUTE_IN LMP OUT [FITCORR]   (the plugin: chuteplugin.so beside LMP)
import os, re, shutil, sys

from lammps_probe import run_and_judge

chute_in, lmp, out = sys.argv[1:4]
fitcorr = sys.argv[4] if len(sys.argv) > 4 else None
plugin = os.path.join(os.path.dirname(os.path.abspath(lmp)), 'chuteplugin.so')
os.makedirs(out, exist_ok=True)
script = os.path.join(os.path.abspath(out), 'chute.in')  # a private copy
shutil.copy(chute_in, script)
base = {'lx': '6', 'ly': '6', 'h': '3', 'n': '150', 'count': 'all', 'theta': '25', 'bagnold': '1.0',
        'run': '300', 'measure': '1', 'zlayer': '2.0', 'lags': '50 100', 'every': '10',
        'block': '10', 'thermo': '100', 'out': 't'}
names = [m.group(1) for m in re.finditer(r'^variable (\w+) index', open(script).read(), re.M)]
names = [n for n in names if n not in ('plugin', 'out_empty_')]
vals = ['nan', 'inf', '-inf', '-1', '0', '0.5', '1e300', '-1e300', '1e-300', '2147483648',
        '9223372036854775808', '1e9', 'x', '']
k = 0
for name in names:
    for v in vals:
        d = os.path.join(out, 'r')
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        args = [lmp, '-in', script, '-var', 'plugin', plugin, '-log', 'none']
        for key, value in dict(base, **{name: v}).items():
            args += ['-var', key] + (value.split() if value else [''])
        rc, flag, what = run_and_judge(args, d, 't.h5', fitcorr)
        print(k, name, repr(v), rc, flag, what, flush=True)
        k += 1
