#!/usr/bin/env bash
# One tab-separated row of fitcorr's Table I for a run file: the values of the given quantities.
#   bench/csv_row.sh RUN.h5 phi_bulk vx lambda_yy lambda_yy_err ...   (fitcorr options via FITCORR_OPTS)
set -euo pipefail
source "$(dirname "$0")/lib.sh"
file=$1; shift
table=$("$build/fitcorr" table --format csv ${FITCORR_OPTS:-} "$file")
row=()
for q in "$@"; do row+=("$(awk -F, -v q="$q" '$1 == q { print $2 }' <<<"$table")"); done
(IFS=$'\t'; echo "${row[*]}")
