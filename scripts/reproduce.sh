#!/usr/bin/env bash
# Runs the paper's experiments: every diagram in diagrams/paper/, and the Figure 4 loop with the
# controller sampled (diagrams/discrete/), writing out/ with the signals, the metrics, the
# figures and out/report.md (the paper's numbers beside ours).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/apps/blocksim run diagrams/paper/*.xml diagrams/discrete/*.xml -o out
./build/apps/blocksim report diagrams/paper/paper_values.json -o out
# The figures docs/reproduction.md shows are these, regenerated.
mkdir -p docs/figures
cp out/*/*.png docs/figures/
echo "Figures, signals, metrics and the report are in out/ (see out/report.md)."
