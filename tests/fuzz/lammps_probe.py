# One LAMMPS run of a mutation probe (style_mutations.py, script_mutations.py), judged: CRASH (a
# signal), HANG (past the timeout), SILENT (a non-zero exit without an ERROR), ERR (its message),
# or OK with its warnings, the files it left and, given FITCORR and a run file, fitcorr table's
# phi_bulk, <v_x> and lambda_yy (an OK run is to be read: should the value have been taken?).
import os, subprocess


def run_and_judge(args, folder, run_file, fitcorr=None, done_word=None, timeout=120):
    try:
        r = subprocess.run(args, cwd=folder, capture_output=True, text=True, timeout=timeout)
        rc, out = r.returncode, r.stdout + r.stderr
    except subprocess.TimeoutExpired:
        return 'TIMEOUT', 'HANG', ''
    err = [l for l in out.splitlines() if 'ERROR' in l][:1]
    if rc < 0 or rc >= 128: return rc, 'CRASH', ''
    if rc != 0: return rc, ('ERR' if err else 'SILENT'), (err or [''])[0][:170]
    flag = 'OK' if done_word is None or done_word in out else 'OK-NOT-DONE'
    warn = sorted(set(l.split(' (/')[0][:150] for l in out.splitlines() if l.startswith('WARNING')))
    files = sorted(os.listdir(folder))
    what = (' / '.join(warn) or '-') + ' | files ' + ','.join(files)
    if fitcorr and run_file in files:
        t = subprocess.run([fitcorr, 'table', run_file], cwd=folder, capture_output=True,
                           text=True, timeout=timeout)
        rows = [l.strip()[:40] for l in t.stdout.splitlines()
                if any(q in l for q in ('phi_bulk', '<v_x>', 'lambda_yy'))]
        what += ' | ' + ' ; '.join(rows[:3])
        if t.returncode: what += ' | fitcorr: ' + t.stderr.strip()[:120]
    return rc, flag, what
