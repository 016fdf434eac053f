#!/usr/bin/env bash
# bench/validation/same_state.py, the registered same-state test of issue #12, on replicas made up
# with a known answer: lambda_yy 1.5 combined standard errors apart is the same state, 2.5 apart is
# not; two replicas instead of three are refused.
#   same_state.sh REPO
set -euo pipefail
repo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
make() {  # FILE LAMBDA_MEAN [N]: every quantity 1.0 +- 0.03, lambda_yy LAMBDA_MEAN +- 0.03
  /usr/bin/python3 - "$@" <<'PY'
import json, sys
path, lam = sys.argv[1], float(sys.argv[2])
n = int(sys.argv[3]) if len(sys.argv) > 3 else 3
q = {k: {"mean": 1.0, "se_replicas": 0.03} for k in
     ("phi_bulk", "vx", "gammadot", "u2ix", "u2iy", "u2iz", "lambda_yy")}
q["lambda_yy"]["mean"] = lam
json.dump({"n": n, "quantities": q}, open(path, "w"))
PY
}
s=$repo/bench/validation/same_state.py
make "$tmp/ref.json" 1.0
make "$tmp/near.json" $(awk 'BEGIN { print 1 + 1.5 * sqrt(2) * 0.03 }')
make "$tmp/far.json" $(awk 'BEGIN { print 1 + 2.5 * sqrt(2) * 0.03 }')
make "$tmp/two.json" 1.0 2
/usr/bin/python3 "$s" "$tmp/near.json" "$tmp/ref.json" > "$tmp/out" || fail "1.5 SE apart: $(cat "$tmp/out")"
grep -q "the same state: yes" "$tmp/out" || fail "1.5 SE apart: $(cat "$tmp/out")"
if /usr/bin/python3 "$s" "$tmp/far.json" "$tmp/ref.json" > "$tmp/out"; then fail "2.5 SE apart called the same"; fi
grep -q "lambda_yy.*differs" "$tmp/out" && grep -q "the same state: no" "$tmp/out" || fail "2.5 SE apart: $(cat "$tmp/out")"
set +e; /usr/bin/python3 "$s" "$tmp/two.json" "$tmp/ref.json" 2> "$tmp/err"; rc=$?; set -e
[ $rc = 2 ] && grep -q "2 replicas, the registration takes three" "$tmp/err" || fail "two replicas: rc $rc, $(cat "$tmp/err")"
echo "PASS: 1.5 combined SE apart the same state, 2.5 apart not; two replicas refused"
