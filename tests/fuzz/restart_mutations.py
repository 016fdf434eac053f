#!/usr/bin/env python3
# Mutation probe of the plugin's restart records (docs/reliability.md, session 22): style_all.in's
# scene run and written to a restart file, then each double of fix chute/base's and the lag
# history's global records set to NaN, inf, -1, 0, 1e12, 1e300, 2.5 or itself + 1, and the file
# read back by the same styles. Printed per run: the value changed, exit code, and the judgement
# (lammps_probe.py); a run that ends OK without a warning about the record read a changed record
# as if it were whole (a silent result).
#   restart_mutations.py LMP PLUGIN OUT
import os, struct, subprocess, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lammps_probe import run_and_judge

lmp, plugin, out = [os.path.abspath(a) for a in sys.argv[1:4]]
os.makedirs(out, exist_ok=True)
here = os.path.dirname(os.path.abspath(__file__))
scene = open(os.path.join(here, 'style_all.in')).read().split('\n')
writer = [l for l in scene if not l.startswith('print')]
open(f'{out}/write.in', 'w').write('\n'.join(writer) + '\nwrite_restart a.restart\n')
keep = ('fix s ', 'pair_style', 'pair_coeff', 'timestep', 'fix i ', 'group', 'compute', 'newton',
        'comm_modify', 'thermo')
reader = ['plugin load ${plugin}', 'read_restart m.restart'] + \
         [l for l in scene if l.startswith(keep)] + ['run 100', 'print "DONE"']
# the reader's fix chute/base makes no scene (it is in the file) and its fix chute/h5 a new file
reader = [l.replace(' fill 200', '').replace(' packing 0.595', '').replace(' bagnold 1.0', '')
          for l in reader]
reader.append('')
reader.insert(len(reader) - 3, 'fix H flow chute/h5 10 5 out2.h5 corr C mode overwrite')
open(f'{out}/read.in', 'w').write('\n'.join(reader))
for f in ('out.h5', 'a.restart'):
    if os.path.exists(f'{out}/{f}'): os.remove(f'{out}/{f}')
subprocess.run([lmp, '-in', 'write.in', '-var', 'plugin', plugin, '-log', 'none'], cwd=out,
               check=True, capture_output=True)
data = open(f'{out}/a.restart', 'rb').read()


def record(style):  # (offset of the first double, number of doubles) of a global fix record
    at = data.find(style.encode() + b'\0') + len(style) + 1
    return at + 4, struct.unpack('i', data[at:at + 4])[0] // 8


silent = 0
for style in ('chute/base', 'chute/history'):
    at, n = record(style)
    for k in range(n):
        old = struct.unpack('d', data[at + 8 * k:at + 8 * k + 8])[0]
        for v in (float('nan'), float('inf'), -1.0, 0.0, 1e12, 1e300, 2.5, old + 1):
            if v == old: continue
            d = bytearray(data)
            d[at + 8 * k:at + 8 * k + 8] = struct.pack('d', v)
            open(f'{out}/m.restart', 'wb').write(d)
            rc, flag, what = run_and_judge([lmp, '-in', 'read.in', '-var', 'plugin', plugin,
                                            '-log', 'none'], out, 'out2.h5', done_word='DONE')
            told = flag == 'ERR' or 'older chutecorr' in what or 'other lags' in what
            if not told: silent += 1
            print(f'{style} value {k} = {v!r}: {rc} {flag} {"" if told else "UNTOLD "}{what[:160]}',
                  flush=True)
print(f'{silent} runs read a changed record without a word', flush=True)
