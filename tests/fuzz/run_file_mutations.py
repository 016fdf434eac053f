#!/usr/bin/env python3
# Mutation probe of run files (docs/reliability.md, session 18): one root attribute or dataset of a
# run file at a time is deleted, retyped, set to 0, -1, NaN, +-inf, 1e300, 1e-300, 2^53, 0.5, 1e9,
# shortened, lengthened, filled or made a scalar; fitcorr fit, table and plot run on each copy.
# Printed: every run that crashed (a signal), hung (30 s), printed nan/inf with exit 0, or failed
# without a message; OUT/results.json holds every run (its exit code and last message line).
# Not in ctest (minutes); h5py and numpy (setup.sh installs them).
#   run_file_mutations.py RUNFILE FITCORR OUT [analysis options, e.g. --mean time]
import h5py, numpy as np, shutil, subprocess, sys, os, json
src, fitcorr, out = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(out, exist_ok=True)
f = h5py.File(src, 'r')
attrs = list(f.attrs.keys())
dsets = []
f.visititems(lambda n, o: dsets.append(n) if isinstance(o, h5py.Dataset) else None)
f.close()
numvals = [0, -1, float('nan'), float('inf'), -float('inf'), 1e300, 1e-300, 2.0**53, 0.5, 1e9]
def muts():
    for a in attrs:
        yield ('attr', a, 'delete', None)
        yield ('attr', a, 'string', None)
        for v in numvals: yield ('attr', a, 'value', v)
        yield ('attr', a, 'len0', None)
        yield ('attr', a, 'len1', None)
        yield ('attr', a, 'len100', None)
    for d in dsets:
        yield ('dset', d, 'delete', None)
        for v in [float('nan'), float('inf'), -1.0, 1e300, 0.0, 1e-300]: yield ('dset', d, 'fill', v)
        yield ('dset', d, 'first0', None)
        yield ('dset', d, 'first1', None)
        yield ('dset', d, 'lastplus', None)
        yield ('dset', d, 'lastminus', None)
        yield ('dset', d, 'int', None)
        yield ('dset', d, 'scalar', None)
        yield ('dset', d, 'onebad', None)
def apply(path, kind, name, how, v):
    g = h5py.File(path, 'r+')
    if kind == 'attr':
        old = g.attrs[name]
        if how == 'delete': del g.attrs[name]
        elif how == 'string': g.attrs[name] = np.bytes_(b'abc')
        elif how == 'value':
            if isinstance(old, np.ndarray): g.attrs[name] = np.full(old.shape, v)
            else: g.attrs[name] = v
        elif how == 'len0': g.attrs[name] = np.zeros(0)
        elif how == 'len1': g.attrs[name] = np.ones(1) * (old[0] if isinstance(old, np.ndarray) and old.size and old.dtype.kind == 'f' else 1.0)
        elif how == 'len100': g.attrs[name] = np.arange(100, dtype=float) + 1
    else:
        d = g[name]; a = d[()]; shape = d.shape
        if how == 'delete': del g[name]
        else:
            if how == 'fill': a = np.full(shape, v)
            elif how == 'first0': a = a[:0]
            elif how == 'first1': a = a[:1]
            elif how == 'lastplus': a = np.concatenate([a, a[..., :1]], axis=-1) if a.ndim else a
            elif how == 'lastminus': a = a[..., :-1] if a.ndim else a
            elif how == 'int': a = a.astype(np.int32)
            elif how == 'scalar': a = np.float64(1.0)
            elif how == 'onebad':
                a = a.copy(); a.flat[a.size // 2] = np.nan
            del g[name]
            if np.ndim(a) >= 1 and how not in ('scalar',):
                g.create_dataset(name, data=a, maxshape=(None,) + a.shape[1:], chunks=True if a.size else None)
            else:
                g.create_dataset(name, data=a)
    g.close()
extra = sys.argv[4:] 
cmds = {'fit': ['fit', '--format', 'json'] + extra, 'table': ['table'] + extra, 'plot': ['plot'] + extra + ['-o']}
results = []
for i, (kind, name, how, v) in enumerate(muts()):
    path = f'{out}/m{i}.h5'
    shutil.copy(src, path)
    try:
        apply(path, kind, name, how, v)
    except Exception:  # a mutation the file cannot take (h5py refuses it): not a case
        os.remove(path); continue
    for c, args in cmds.items():
        a = [fitcorr] + args + ([f'{out}/plot{i}'] if c == 'plot' else []) + [path]
        try:
            r = subprocess.run(a, capture_output=True, text=True, timeout=30)
            rc, so, se = r.returncode, r.stdout, r.stderr
        except subprocess.TimeoutExpired:
            rc, so, se = 'TIMEOUT', '', ''
        flag = ''
        if rc == 'TIMEOUT': flag = 'HANG'
        elif rc < 0 or rc >= 128: flag = 'CRASH'
        elif 'AddressSanitizer' in se or 'runtime error' in se: flag = 'ASAN'
        elif rc == 0 and any(w in so.lower() for w in ['nan', 'inf', '-nan']): flag = 'NONFINITE'
        elif rc != 0 and not se.strip(): flag = 'SILENT'
        results.append(dict(i=i, kind=kind, name=name, how=how, v=str(v), cmd=c, rc=str(rc), flag=flag,
                            err=se.strip().splitlines()[-1][:200] if se.strip() else ''))
        if flag: print(i, kind, name, how, v, c, rc, flag, (se.strip().splitlines() or [''])[-1][:160], flush=True)
    os.remove(path); shutil.rmtree(f'{out}/plot{i}', ignore_errors=True)
json.dump(results, open(f'{out}/results.json', 'w'), indent=0)
print('done', len(results))
