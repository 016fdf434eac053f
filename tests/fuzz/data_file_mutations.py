#!/usr/bin/env python3
# Mutation probe of fix chute/base bfile (docs/reliability.md, session 18): the first 20 lines of a
# LAMMPS data file, each deleted, doubled, cut, or one word set to NaN, inf, -1, 0, 0.5, 1e300,
# 1e-300, 2^31, 2^63, 1, 2 or text; LAMMPS runs INPUT (which names the data file small.data) on
# each. Printed per run: exit code, ERROR or "OK NATOMS n" (the atoms made: a base of fewer grains
# than the file's is a silent result).
#   data_file_mutations.py DATAFILE INPUT LMP OUT   (the plugin: chuteplugin.so beside LMP)
import subprocess, sys, os
data, inp, lmp, out = sys.argv[1:5]
plugin = os.path.join(os.path.dirname(os.path.abspath(lmp)), 'chuteplugin.so')  # the build's
os.makedirs(out, exist_ok=True)
L = open(data).read().split('\n')
vals = ['nan', 'inf', '-1', '0', '1e300', '-1e300', '2147483648', '9223372036854775808', '0.5', 'x', '2', '1', '1e-300']
muts = []
for i in range(min(len(L), 20)):
    muts += [('del', i, None, None), ('dup', i, None, None), ('trunc', i, None, None)]
    for j in range(min(len(L[i].split()), 7)):
        muts += [('set', i, j, v) for v in vals]
muts += [('cut', len(L) // 2, None, None), ('cut', 12, None, None), ('empty', 0, None, None)]
bad = 0
for k, (how, i, j, v) in enumerate(muts):
    M = list(L)
    if how == 'del': del M[i]
    elif how == 'dup': M.insert(i, M[i])
    elif how == 'trunc': M[i] = M[i][:len(M[i]) // 2]
    elif how == 'cut': M = M[:i]
    elif how == 'empty': M = []
    else:
        w = M[i].split()
        if j < len(w): w[j] = v
        M[i] = ' '.join(w)
    open(f'{out}/small.data', 'w').write('\n'.join(M))
    src = open(inp).read().replace('small.data', f'{out}/small.data')
    open(f'{out}/run.in', 'w').write(src + '\nvariable nb equal count(all)\nprint "NATOMS ${nb}"\n')
    try:
        r = subprocess.run([lmp, '-in', f'{out}/run.in', '-var', 'plugin', plugin, '-log', 'none'], capture_output=True, text=True, timeout=60)
        rc, so = r.returncode, r.stdout + r.stderr
    except subprocess.TimeoutExpired:
        rc, so = 'TIMEOUT', ''
    err = [l for l in so.splitlines() if 'ERROR' in l][:1]
    warn = [l for l in so.splitlines() if 'WARNING' in l][:2]
    nat = [l for l in so.splitlines() if l.startswith('NATOMS')]
    flag = ''
    if rc == 'TIMEOUT': flag = 'HANG'
    elif rc < 0 or rc >= 128: flag = 'CRASH'
    elif rc != 0 and not err: flag = 'SILENT'
    elif rc == 0: flag = 'OK ' + (nat[0] if nat else '?')
    print(k, how, i, j, repr(v), rc, flag, (err or warn or [''])[0][:160], flush=True)
