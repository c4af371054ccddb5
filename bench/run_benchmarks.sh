#!/usr/bin/env bash
# Runs the benchmarks with repetitions and prints medians, and the engine's overhead as the ratio
# of the engine's median to the hand-written baseline's, both measured in this one run.
# Usage: bench/run_benchmarks.sh [build-dir]
set -euo pipefail
build="${1:-build}"
json="$(mktemp)"
sweep_json="$(mktemp)"
trap 'rm -f "$json" "$sweep_json"' EXIT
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
# Sweeps. The repetitions of the benchmarks are interleaved at random, so that the machine's load
# changing during the run does not pass for a difference between them.
"$build/bench/blocksim_bench_sweep" --benchmark_repetitions=5 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_out="$sweep_json" --benchmark_out_format=json
python3 - "$sweep_json" <<'PY'
import json, sys
medians = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"]
           if b.get("aggregate_name") == "median"}
# 8 runs an iteration (sweep_bench.cc); times in ms.
one = 8e3 / medians["BM_SweepFigure4/threads:1/real_time"]["real_time"]
two = 8e3 / medians["BM_SweepFigure4/threads:2/real_time"]["real_time"]
print(f"sweep of 8 Figure 4 runs (median wall time): {one:.2f} runs/s on 1 thread, "
      f"{two:.2f} on 2; 2 threads / 1: {two / one:.2f}")
for arg, what in (("0", "whole"), ("1", "cut to one step")):
    sweep = medians[f"BM_SweepRun/one_step:{arg}"]["cpu_time"]
    lone = medians[f"BM_LoneRun/one_step:{arg}"]["cpu_time"]
    print(f"run {what}: sweep run {sweep:.3g} ms / lone run (load + compile + run) {lone:.3g} ms "
          f"(median CPU time): {sweep / lone:.3f}")
PY
"$build/bench/blocksim_bench_render" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
