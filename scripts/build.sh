#!/usr/bin/env bash
# Configures and builds blocksim in build/ (Release, warnings as errors, tests and benchmarks).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBLOCKSIM_WERROR=ON -DBLOCKSIM_BUILD_BENCH=ON
cmake --build build -j2
