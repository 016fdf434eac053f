#!/usr/bin/env python3
# Mutation probe of the four styles' arguments (docs/reliability.md, session 19): each word after
# the style name of the style lines of INPUT set to NaN, inf, -inf, -1, 0, 0.5, 1e300, -1e300,
# 1e-300, 2^31, 2^63, 1e9, text or an empty word, deleted, doubled, or the line cut there; LAMMPS
# runs each copy in a folder of its own. Printed per run: exit code and verdict (lammps_probe.py).
#   style_mutations.py INPUT LMP OUT [STYLES [FITCORR]]   (STYLES e.g. chute/corr,chute/h5 or all;
#   the plugin: chuteplugin.so beside LMP)
import os, shutil, sys

from lammps_probe import run_and_judge

inp, lmp, out = sys.argv[1:4]
styles = ('chute/base', 'chute/layer', 'chute/corr', 'chute/h5')
if len(sys.argv) > 4 and sys.argv[4] != 'all': styles = tuple(sys.argv[4].split(','))
fitcorr = sys.argv[5] if len(sys.argv) > 5 else None
plugin = os.path.join(os.path.dirname(os.path.abspath(lmp)), 'chuteplugin.so')
vals = ['nan', 'inf', '-inf', '-1', '0', '0.5', '1e300', '-1e300', '1e-300', '2147483648',
        '9223372036854775808', '1e9', 'x', '""']
L = open(inp).read().split('\n')
muts = []
for i, line in enumerate(L):
    w = line.split()
    if len(w) < 4 or w[0] not in ('fix', 'compute') or w[3] not in styles: continue
    for j in range(4, len(w)):
        muts += [(i, j, 'set', v) for v in vals] + [(i, j, how, None) for how in ('del', 'dup', 'cut')]
for k, (i, j, how, v) in enumerate(muts):
    M = list(L)
    w = M[i].split()
    word = w[j]
    if how == 'set': w[j] = v
    elif how == 'del': del w[j]
    elif how == 'dup': w.insert(j, w[j])
    else: w = w[:j]
    M[i] = ' '.join(w)
    d = os.path.join(out, 'r')
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    open(os.path.join(d, 'run.in'), 'w').write('\n'.join(M))
    rc, flag, what = run_and_judge([lmp, '-in', 'run.in', '-var', 'plugin', plugin, '-log', 'none'],
                                   d, 'out.h5', fitcorr, done_word='DONE', timeout=60)
    print(k, w[3] if len(w) > 3 else '?', j, word, how, v, rc, flag, what, flush=True)
