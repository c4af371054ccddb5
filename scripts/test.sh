#!/usr/bin/env bash
# Builds blocksim, runs every test, then installs it and builds and runs the embedding example
# against the installed package, as an outside project would.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j2

prefix="$(mktemp -d)"
trap 'rm -rf "$prefix"' EXIT
cmake --install build --prefix "$prefix/install" > /dev/null
cmake -S examples/embed -B "$prefix/embed" -G Ninja -DCMAKE_PREFIX_PATH="$prefix/install"
cmake --build "$prefix/embed" -j2
"$prefix/embed/fig4_embed"
