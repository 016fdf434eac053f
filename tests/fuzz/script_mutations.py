#!/usr/bin/env python3
# Mutation probe of inputs/chute.in's variables (docs/reliability.md, session 19): a small measured
# scene (6 d x 6 d, h 3, 300 steps), each variable the script declares set in turn to NaN, inf,
# -inf, -1, 0, 0.5, 1e300, -1e300, 1e-300, 2^31, 2^63, 1e9, text or an empty word. Printed per run:
# exit code and CRASH / HANG / SILENT (a non-zero exit without an ERROR) / ERR (its message) / OK
# with its warnings and, with FITCORR, fitcorr table's phi_bulk, <v_x> and lambda_yy of the run
# file (an OK run is to be read: should the value have been taken?).
#   script_mutations.py CHUTE_IN LMP OUT [FITCORR]   (the plugin: chuteplugin.so beside LMP)
import os, re, shutil, subprocess, sys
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
        try:
            r = subprocess.run(args, cwd=d, capture_output=True, text=True, timeout=120)
            rc, so = r.returncode, r.stdout + r.stderr
        except subprocess.TimeoutExpired:
            rc, so = 'TIMEOUT', ''
        err = [l for l in so.splitlines() if 'ERROR' in l][:1]
        warn = sorted(set(l.split(' (/')[0][:150] for l in so.splitlines() if l.startswith('WARNING')))
        flag, what = 'ERR', (err or [''])[0][:170]
        if rc == 'TIMEOUT': flag = 'HANG'
        elif rc < 0 or rc >= 128: flag = 'CRASH'
        elif rc != 0 and not err: flag = 'SILENT'
        elif rc == 0:
            flag = 'OK'
            what = ' / '.join(warn) or '-'
            files = sorted(os.listdir(d))
            what += ' | files ' + ','.join(files)
            if fitcorr and 't.h5' in files:
                t = subprocess.run([fitcorr, 'table', 't.h5'], cwd=d, capture_output=True,
                                   text=True, timeout=120)
                rows = [l.strip()[:40] for l in t.stdout.splitlines()
                        if any(q in l for q in ('phi_bulk', '<v_x>', 'lambda_yy'))]
                what += ' | ' + ' ; '.join(rows[:3]) + (' | fitcorr: ' + t.stderr.strip()[:120] if t.returncode else '')
        print(k, name, repr(v), rc, flag, what, flush=True)
        k += 1
