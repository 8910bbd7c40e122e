#!/usr/bin/env bash
# The figures and verdict of docs/compare.md, made by running the shipped
# worked example (scenarios/studies/class158-autumn-sander-vs-wsp.toml) and
# copying its report's figures to docs/figures/compare-*.svg and its verdict
# to docs/figures/compare-verdict.txt.
#
#   bash scripts/compare-figures.sh [LABRADOR]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=$(realpath "${1:-build/labrador}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$exe" study scenarios/studies/class158-autumn-sander-vs-wsp.toml -q -o "$work/out"
for f in stopping_distance_cdf_{1,2,3} paired_difference_cdf_{1,2,3} \
  mean_difference overrun_probability; do
  cp "$work/out/figure-$f.svg" "docs/figures/compare-${f//_/-}.svg"
done
cp "$work/out/verdict.txt" docs/figures/compare-verdict.txt
cp "$work/out/comparison.csv" docs/figures/compare-comparison.csv
