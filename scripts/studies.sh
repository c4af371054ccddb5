#!/usr/bin/env bash
# Runs the paper's studies (studies/paper/): the omega0 sweep, the 200-plant Monte Carlo and the
# 100 noise seeds, each into out/studies/<study>/ (runs.csv, summary.json, signals/, figures/),
# and copies their figures to docs/figures/studies/<study>/, which docs/reproduction.md shows.
# About 2.5 to 3 minutes of CPU, most of it the Monte Carlo (docs/reproduction.md, Studies).
# BLOCKSIM_JOBS sets the runs at once (default: one per core).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
jobs="${BLOCKSIM_JOBS:-$(nproc)}"
for study in omega0_sweep plant_uncertainty noise_seeds; do
  ./build/apps/blocksim sweep "studies/paper/$study.xml" -o out/studies -j "$jobs"
  # Only this sweep's figures: one a changed study no longer draws must not linger.
  rm -rf "docs/figures/studies/$study"
  mkdir -p "docs/figures/studies/$study"
  cp "out/studies/$study/figures/"*.png "docs/figures/studies/$study/"
done
echo "Results are in out/studies/<study>/; figures copied to docs/figures/studies/."
