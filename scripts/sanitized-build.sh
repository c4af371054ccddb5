#!/usr/bin/env bash
# Configures and builds build-sanitize/: clang, AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer over every target, and the libFuzzer targets of tests/fuzz, so that
# the sanitizer suite (scripts/sanitize.sh) and the fuzzing run (scripts/fuzz.sh) share one
# build. Arguments, if any, are the targets to build (default: all).
#   bash scripts/sanitized-build.sh
#   bash scripts/sanitized-build.sh fuzz_loader fuzz_expression
set -euo pipefail
cd "$(dirname "$0")/.."

# -O1 keeps stack traces exact and the paper's long runs bearable; no NDEBUG, so that Eigen's
# bounds assertions stay on. The benchmarks are left out: they test speed, not correctness.
# BLOCKSIM_FUZZ turns address,undefined on for the whole project and adds libFuzzer's coverage.
CC=clang-14 CXX=clang++-14 cmake -S . -B build-sanitize -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DBLOCKSIM_FUZZ=ON \
  -DBLOCKSIM_BUILD_BENCH=OFF -DBLOCKSIM_WERROR=ON > /dev/null
if [ "$#" -eq 0 ]; then
  cmake --build build-sanitize -j2
else
  cmake --build build-sanitize -j2 --target "$@"
fi
