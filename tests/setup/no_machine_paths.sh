#!/usr/bin/env bash
# No committed file names a machine path (the brief's hygiene rule): a home or /tmp folder, or
# this checkout's own absolute path (archived LAMMPS logs name source files by the path the
# plugin was built from; bench/validation/archive_column.sh writes them as $CHUTECORR_SOURCE).
#   tests/setup/no_machine_paths.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if ! git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  echo "not a git checkout: nothing to check"
  exit 0
fi
self=tests/setup/no_machine_paths.sh
found=$(git ls-files -z -- . ":!$self" | xargs -0 grep -l -I -E -e '/(root|home)/' -e '/tmp/' \
  -e "$(pwd)/" 2> /dev/null || true)
if [ -n "$found" ]; then
  echo "machine paths in committed files:"
  for f in $found; do grep -n -I -E -e '/(root|home)/' -e '/tmp/' -e "$(pwd)/" "$f" | head -3 | sed "s|^|$f:|"; done
  exit 1
fi
echo "no machine paths in $(git ls-files | wc -l) committed files"
