# Sourced by the tests of bench scripts that write into the tree they belong to (inputs/states,
# bench/validation): $tmp, a temporary folder removed on exit; fail MESSAGE; and
# bench_tree SCRIPT...: $tree, a tree of its own under $tmp holding bench/lib.sh, bench/resume.sh
# and each SCRIPT (a path under bench/, e.g. validation/refit.sh) copied from $repo, so that the
# script under test writes there, never into the repository.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
bench_tree() {
  tree=$tmp/tree
  mkdir -p "$tree/bench/validation" "$tree/inputs/states" "$tree/build"
  cp "$repo/bench/lib.sh" "$repo/bench/resume.sh" "$tree/bench/"
  local script
  for script in "$@"; do cp "$repo/bench/$script" "$tree/bench/$script"; done
}
