#!/usr/bin/env bash
# ctest paper_tables_check: reruns seed 1 of a few cells of the paper's Tables II and III
# (configs/paper_table{2,3}_check.yaml, full 28,800-tick runs) and checks each run against the
# committed results/paper/table{2,3}.json (`m2m check --same-seeds`: within the cell's 95% CI).
#   scripts/check_paper_tables.sh M2M SOURCE_DIR OUT_DIR INSTRUMENTED
# Exits 77 (skipped) in sanitizer builds, which run these 8-hour simulations many times slower.
set -euo pipefail
m2m=$1 src=$2 out=$3 instrumented=${4:-OFF}
if [[ $instrumented == ON ]]; then
  echo "paper_tables_check: skipped in a sanitizer build; the Release build runs it"
  exit 77
fi
mkdir -p "$out"
for t in 2 3; do
  "$m2m" run "$src/configs/paper_table${t}_check.yaml" -o "$out/paper_table${t}_check.json" \
    -j 2 --quiet
  "$m2m" check "$out/paper_table${t}_check.json" --baseline "$src/results/paper/table${t}.json" \
    --same-seeds
done
