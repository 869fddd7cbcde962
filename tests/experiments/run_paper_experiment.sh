#!/usr/bin/env bash
# ctest: run experiments/paper.yaml into a fresh folder, check its tables independently
# (scipy) and that they are byte-identical to the committed results/paper/ (README.md and
# run.yaml name the folders of the run, so they are left out).
set -euo pipefail
lkcalib=$1
source_dir=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$lkcalib" experiment "$source_dir/experiments/paper.yaml" --out "$out/paper" > /dev/null
/usr/bin/python3 "$source_dir/tests/experiments/check_tables.py" "$out/paper"
status=0
for file in errors.csv errors_lopo.csv table1.csv table1.md table1.tex table1_lopo.csv table1_lopo.md \
            table2.csv table2_lopo.csv table3.csv table3_lopo.csv ground_truth_errors.csv; do
  if ! cmp -s "$out/paper/$file" "$source_dir/results/paper/$file"; then
    echo "results/paper/$file differs from a fresh run: regenerate with scripts/reproduce"
    status=1
  fi
done
exit $status
