#!/usr/bin/env python3
# Mutation probe of fitcorr import (docs/reliability.md, session 18): the first lines of fix ave/time
# (mode vector) and fix ave/chunk output written by LAMMPS, each deleted, doubled, cut, or one word
# set to NaN, inf, -1, 0, 1e300, +-2^63, 0.5 or text; each mutated pair imported (--lags 10,30
# --vx-column 4 --area 64: the outputs of a 8 d x 8 d box with compute chute/layer lags 10 30) and,
# when imported, fitted. Printed: crashes, hangs, failures without a message, and imports that
# wrote a file the reader then refuses.
#   import_mutations.py CORR.txt PROFILE.txt FITCORR OUT
import subprocess, sys, os
corr, prof, fitcorr, out = sys.argv[1:5]
os.makedirs(out, exist_ok=True)
C = open(corr).read().split('\n'); P = open(prof).read().split('\n')
vals = ['nan', 'inf', '-1', '0', '1e300', '2147483648', '9223372036854775808', '-9223372036854775809', '1e18', '0.5', 'x', '']
def variants(lines):
    for i, l in enumerate(lines[:12]):
        yield ('del', i, None, None)
        yield ('dup', i, None, None)
        yield ('trunc', i, None, None)
        w = l.split()
        for j in range(min(len(w), 4)):
            for v in vals: yield ('set', i, j, v)
    yield ('cut', len(lines) // 2, None, None)
def apply(lines, m):
    how, i, j, v = m; L = list(lines)
    if how == 'del': del L[i]
    elif how == 'dup': L.insert(i, L[i])
    elif how == 'trunc': L[i] = L[i][:len(L[i]) // 2]
    elif how == 'cut': L = L[:i]
    else:
        w = L[i].split()
        if j < len(w): w[j] = v
        L[i] = ' '.join(w)
    return '\n'.join(L)
bad = 0; n = 0
for which, lines in (('corr', C), ('prof', P)):
    for m in variants(lines):
        n += 1
        cp, pp = f'{out}/c.txt', f'{out}/p.txt'
        open(cp, 'w').write(apply(C, m) if which == 'corr' else '\n'.join(C))
        open(pp, 'w').write(apply(P, m) if which == 'prof' else '\n'.join(P))
        a = [fitcorr, 'import', cp, '--lags', '10,30', '--profile', pp, '--vx-column', '4', '--area', '64', '--z-layer', '5', '-o', f'{out}/i.h5', '--overwrite']
        try:
            r = subprocess.run(a, capture_output=True, text=True, timeout=30); rc, se = r.returncode, r.stderr
        except subprocess.TimeoutExpired:
            rc, se = 'TIMEOUT', ''
        flag = ''
        if rc == 'TIMEOUT': flag = 'HANG'
        elif rc < 0 or rc >= 128: flag = 'CRASH'
        elif rc != 0 and not se.strip(): flag = 'SILENT'
        elif rc == 0:
            try:
                r2 = subprocess.run([fitcorr, 'fit', '--format', 'json', f'{out}/i.h5'], capture_output=True, text=True, timeout=30)
                if r2.returncode < 0 or r2.returncode >= 128: flag = 'FITCRASH'
                elif r2.returncode == 2: flag = 'IMPORTED_UNREADABLE:' + r2.stderr.strip().splitlines()[-1][:120]
            except subprocess.TimeoutExpired:
                flag = 'FITHANG'
        if flag:
            bad += 1; print(which, m, rc, flag, se.strip()[-150:], flush=True)
print('done', n, 'bad', bad)
