#!/usr/bin/env bash
# Runs the benchmarks with repetitions and prints medians, and the engine's overhead as the ratio
# of the engine's median to the hand-written baseline's, both measured in this one run.
# Usage: bench/run_benchmarks.sh [build-dir]
set -euo pipefail
build="${1:-build}"
json="$(mktemp)"
trap 'rm -f "$json"' EXIT
"$build/bench/blocksim_bench_simulation" --benchmark_repetitions=7 \
  --benchmark_report_aggregates_only=true --benchmark_out="$json" --benchmark_out_format=json
python3 - "$json" <<'PY'
import json, sys
runs = {b["run_name"]: b["real_time"] for b in json.load(open(sys.argv[1]))["benchmarks"]
        if b.get("aggregate_name") == "median"}
engine, baseline = runs["BM_OscillatorEngine"], runs["BM_OscillatorHandWritten"]
print(f"engine / hand-written (median, same run): {engine / baseline:.2f}")
print(f"paper Figure 4 run (median): {runs['BM_PaperFigure4Run']:.1f} ms")
PY
"$build/bench/blocksim_bench_render" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
