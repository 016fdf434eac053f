#!/usr/bin/env bash
# The counts of the suite that the README and docs/reliability.md give are the suite's own: the
# tests ctest lists, those .ci/run's AddressSanitizer subset selects, and the hostile cases
# (by hand they went stale: the README said 333 hostile cases when there were 347).
#   tests/setup/doc_counts.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
# ctest -N rewrites its build's Testing/Temporary/LastTest.log, which the ctest running this test
# is writing: it lists a copy of the build's CTestTestfile.cmake files instead (their includes of
# the discovered gtest cases are absolute paths)
listing=$(mktemp -d)
trap 'rm -rf "$listing"' EXIT
(cd "$build" && find . -name CTestTestfile.cmake) | while read -r f; do
  mkdir -p "$listing/$(dirname "$f")" && cp "$build/$f" "$listing/$f"
done
count() { (cd "$listing" && ctest -N "$@" | sed -n 's/^Total Tests: //p'); }
total=$(count)
# the subset .ci/run gives the AddressSanitizer build, read from .ci/run itself
asan_re=$(sed -n 's/^(cd build-asan && ctest .* -R "\([^"]*\)").*/\1/p' "$src/.ci/run")
[ -n "$asan_re" ] || fail ".ci/run: no 'cd build-asan && ctest ... -R \"...\"' line to count"
asan=$(count -R "$asan_re")
hostile=$(count -R "Hostile|BadInput|BadOption")
grep -q "the same $total-test ctest suite passes against all three in CI, plus $asan tests under AddressSanitizer" "$src/README.md" ||
  fail "README.md: not '$total-test ctest suite ... plus $asan tests under AddressSanitizer': $(grep -o '[0-9]*-test ctest suite[^|]*' "$src/README.md")"
grep -q "| hostile input | $hostile cases (" "$src/README.md" ||
  fail "README.md: not '| hostile input | $hostile cases': $(grep -o '| hostile input | [0-9]* cases' "$src/README.md")"
grep -q "^Together $hostile hostile LAMMPS and fitcorr cases" "$src/docs/reliability.md" ||
  fail "docs/reliability.md: not 'Together $hostile hostile': $(grep -o '^Together [0-9]* hostile' "$src/docs/reliability.md")"
echo "README.md and docs/reliability.md count $total tests, $asan under AddressSanitizer, $hostile hostile"
