#!/usr/bin/env python3
# Mutation probe of fitcorr's command line (docs/reliability.md, session 23): each option of fit,
# table (one file and --replicas of two), plot and import in turn given each of a set of hostile
# values, alone, on a valid run file (tests/fuzz/run_file_all.in's a.h5) or LAMMPS text output
# (tests/fuzz/text_output.in's corr.txt, prof.txt); then pairs of options that contradict each
# other. Printed: every run that crashed (a signal), hung (120 s), failed without a message, or
# printed nan/inf with exit 0; and the options whose value was taken (exit 0), with the figures
# it gave, to be read: should the value have been taken? OUT/results.json holds every run.
# Not in ctest (minutes).
#   cli_mutations.py RUNFILE CORR.txt PROF.txt FITCORR OUT [REPLICA_A REPLICA_B]
# REPLICA_A and REPLICA_B, two replicas of one measurement that fitcorr can fit (a column's
# repK.h5 and repK+1.h5), let the --replicas cases reach the analysis; without them RUNFILE is
# given twice, and refused as a copy before any option is used. PROBE_ONLY=replicas (or fit,
# table, plot, import) runs one base's cases alone.
import json, os, shutil, subprocess, sys

run_file, corr, prof, fitcorr, out = sys.argv[1:6]
run_file, corr, prof, fitcorr = (os.path.abspath(p) for p in (run_file, corr, prof, fitcorr))
pair = [os.path.abspath(p) for p in sys.argv[6:8]] if len(sys.argv) > 7 else [run_file, run_file]
only = os.environ.get('PROBE_ONLY')
os.makedirs(out, exist_ok=True)
values = ['nan', 'inf', '-inf', '-1', '0', '1e-300', '1e300', '2147483648', '1e6', '', 'abc',
          '0x10', '1e3', '0.25', '3', '-0', '1,2']
analysis = ['--points', '--spacing', '--rmin', '--rmax', '--epsilon', '--bootstrap', '--seed',
            '--bootstrap-block', '--gdot-window', '--phi-window', '--fraction', '--mean',
            '--first-blocks']
fast = ['--bootstrap', '20']  # a quick bootstrap unless the option under test is --bootstrap
bases = {
    'fit': ['fit', run_file, '--format', 'json'],
    'table': ['table', run_file, '--format', 'json'],
    'replicas': ['table'] + pair + ['--replicas', '--format', 'json'],
    'plot': ['plot', run_file, '-o', 'figs'],
}
imports = ['import', corr, '--lags', '10,30', '--dt', '0.01', '--theta', '25', '--z-layer', '5',
           '--area', '64', '--profile', prof, '--vx-column', '4', '--bin', '1', '-o', 'x.h5']
import_options = ['--lags', '--components', '--dt', '--theta', '--z-layer', '--area', '--profile',
                  '--vx-column', '--bin']


def with_option(base, opt, val):
    args = list(base)
    if opt in args:
        args[args.index(opt) + 1] = val
    else:
        args += [opt, val]
    if opt != '--bootstrap' and base[0] != 'import':
        args += fast
    return args


def cases():
    for name, base in bases.items():
        for opt in analysis:
            for v in values:
                yield name, opt + '=' + v, with_option(base, opt, v)
        for opt in ['--format'] + (['-o'] if name != 'fit' else []):
            for v in ['', 'xml', '/', '/nonexistent/dir/f', '.', 'a\nb']:
                yield name, opt + '=' + repr(v), with_option(base, opt, v)
    for v in values + ['0.2', '0.2000000001']:  # 0.2 tau0: a lag of the columns' replicas
        yield 'replicas', '--lambda-at=' + v, with_option(bases['replicas'], '--lambda-at', v)
    for opt in import_options:
        for v in values + ['10,10', '30,10', '10,-1', '10,1e300', '10', 'xx,yy', '/nonexistent']:
            yield 'import', opt + '=' + v, with_option(imports, opt, v)
    # options that contradict each other
    pairs = [('--rmin', '3', '--rmax', '1'), ('--rmin', '1', '--rmax', '1'),
             ('--points', '1000', '--rmax', '2'), ('--spacing', '0.3', '--points', '4'),
             ('--spacing', '100', '--points', '4'), ('--first-blocks', '1', '--bootstrap', '200'),
             ('--bootstrap-block', '1000', '--first-blocks', '2'),
             ('--epsilon', '1e-300', '--points', '4'), ('--epsilon', '1e300', '--points', '4'),
             ('--gdot-window', '1e-3', '--phi-window', '1e-3'),
             ('--mean', 'time', '--first-blocks', '1'), ('--fraction', '0.999', '--rmax', '0.5')]
    for name, base in bases.items():
        for a, av, b, bv in pairs:
            yield name, f'{a}={av} {b}={bv}', with_option(with_option(base, a, av), b, bv)


def judge(args, folder):
    try:
        r = subprocess.run([fitcorr] + args, cwd=folder, capture_output=True, text=True,
                           timeout=120)
    except subprocess.TimeoutExpired:
        return 'TIMEOUT', 'HANG', ''
    rc, so, se = r.returncode, r.stdout, r.stderr
    last = (se.strip().splitlines() or [''])[-1][:170]
    if rc < 0 or rc >= 128:
        return rc, 'CRASH', last
    if rc != 0:
        return rc, ('ERR' if se.strip() else 'SILENT'), last
    flag = 'NAN' if any(w in so for w in ('nan', 'inf')) and 'infinity' not in so else 'OK'
    return rc, flag, (last + ' | ' + so.strip().replace('\n', ' ')[:170])


results = []
for i, (name, what, args) in enumerate(c for c in cases() if only in (None, c[0])):
    folder = os.path.join(out, str(i))
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    rc, flag, msg = judge(args, folder)
    results.append({'i': i, 'sub': name, 'what': what, 'rc': rc, 'flag': flag, 'msg': msg})
    if flag in ('CRASH', 'HANG', 'SILENT', 'NAN'):
        print(i, name, what, rc, flag, msg, flush=True)
    shutil.rmtree(folder, ignore_errors=True)
json.dump(results, open(os.path.join(out, 'results.json'), 'w'), indent=1)
taken = [r for r in results if r['flag'] == 'OK']
print('taken (exit 0):')
for r in taken:
    print(' ', r['sub'], r['what'])
print('done', len(results), 'runs:', {f: sum(r['flag'] == f for r in results)
                                     for f in ('ERR', 'OK', 'NAN', 'SILENT', 'CRASH', 'HANG')})
