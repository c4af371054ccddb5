#!/usr/bin/env bash
# Runs the benchmarks with repetitions and prints medians, and the engine's overhead as the ratio
# of the engine's median to the hand-written baseline's, both measured in this one run.
# Usage: bench/run_benchmarks.sh [build-dir]
set -euo pipefail
build="${1:-build}"
json="$(mktemp)"
sweep_json="$(mktemp)"
startup_json="$(mktemp)"
scale_json="$(mktemp)"
memory_json="$(mktemp)"
trap 'rm -f "$json" "$sweep_json" "$startup_json" "$scale_json" "$memory_json"' EXIT
"$build/bench/blocksim_bench_simulation" --benchmark_repetitions=7 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true --benchmark_out="$json" --benchmark_out_format=json
python3 - "$json" <<'PY'
import json, sys
runs = {b["run_name"]: b["real_time"] for b in json.load(open(sys.argv[1]))["benchmarks"]
        if b.get("aggregate_name") == "median"}
engine, baseline = runs["BM_OscillatorEngine"], runs["BM_OscillatorHandWritten"]
print(f"engine / hand-written (median, same run): {engine / baseline:.2f}")
figure4, fused = runs["BM_PaperFigure4Run"], runs["BM_PaperFigure4Fused"]
print(f"paper Figure 4 run (median): {figure4:.1f} ms, fused by hand {fused:.1f} ms; "
      f"blocksim / fused: {figure4 / fused:.2f}")
for name, what in (("BM_PaperFigure4Dopri5", "rtol 1e-5, atol 1e-6"),
                   ("BM_PaperFigure4Dopri5Loose", "rtol 1e-3, atol 1e-6")):
    print(f"paper Figure 4 with dopri5 ({what}, median): {runs[name]:.1f} ms; "
          f"dopri5 / rk4: {runs[name] / figure4:.2f}")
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
# Start-up of whole processes, each against /bin/true started the same way.
"$build/bench/blocksim_bench_startup" --benchmark_repetitions=9 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_out="$startup_json" --benchmark_out_format=json
python3 - "$startup_json" <<'PY'
import json, sys
medians = {b["run_name"]: b["real_time"] for b in json.load(open(sys.argv[1]))["benchmarks"]
           if b.get("aggregate_name") == "median"}
base = medians.pop("BM_StartTrue/real_time")
print(f"/bin/true: {base:.2f} ms (median wall time)")
for name, value in medians.items():
    print(f"{name.split('/')[0]}: {value:.2f} ms, {value - base:.2f} ms over /bin/true, "
          f"{value / base:.1f} times it")
PY
# Scale: per-unit medians against the smallest model's, from one run.
"$build/bench/blocksim_bench_scale" --benchmark_repetitions=5 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_out="$scale_json" --benchmark_out_format=json
python3 - "$scale_json" <<'PY'
import json, sys
medians = [b for b in json.load(open(sys.argv[1]))["benchmarks"]
           if b.get("aggregate_name") == "median"]
for family, counter, scale, unit in (
        ("BM_Chain", "per_step_per_leaf", 1e9, "ns per rk4 step per leaf"),
        ("BM_LoadCompileChain", "per_leaf", 1e6, "us per leaf to load and compile"),
        ("BM_PaperLoops", "per_loop", 1e3, "ms per loop for 2 s simulated"),
        ("BM_PaperLoopsJoined", "per_loop", 1e3, "ms per loop for 2 s simulated, joined")):
    rows = sorted((int(b["run_name"].split("/")[1]), b[counter]) for b in medians
                  if b["run_name"].startswith(family + "/"))
    smallest = rows[0][1]
    for size, value in rows:
        print(f"{family}/{size}: {value * scale:.4g} {unit}, {value / smallest:.2f} times "
              f"{family}/{rows[0][0]}'s")
PY
# Heap per leaf, counted allocation by allocation (one run each: the counts do not vary).
"$build/bench/blocksim_bench_memory" --benchmark_out="$memory_json" --benchmark_out_format=json
python3 - "$memory_json" <<'PY'
import json, sys
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    leaves = b["run_name"].split("/")[1]
    print(f"chain of {leaves}: peak heap {b['peak_per_leaf']:.0f} B per leaf from load to run end, "
          f"{b['held_per_leaf']:.0f} B per leaf held by the model and its simulator")
PY
"$build/bench/blocksim_bench_render" --benchmark_repetitions=5 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
