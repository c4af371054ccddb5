#!/usr/bin/env bash
# Installs every Debian 12 package blocksim needs to build, test, run and render.
# Idempotent: apt-get skips what is already installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libboost-dev libpugixml-dev libmuparser-dev libcli11-dev nlohmann-json3-dev
  libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core libgraphviz-dev graphviz
  libgtest-dev libgmock-dev libbenchmark-dev libxml2-utils
  # scripts/check-format.sh, which CI runs.
  clang-format
  # scripts/sanitize.sh and scripts/fuzz.sh: clang 14 with its sanitizer and libFuzzer runtimes,
  # llvm-symbolizer for readable reports, ccache for their rebuilds.
  clang clang-14 libclang-rt-14-dev llvm ccache
)

sudo_if_needed=()
if [ "$(id -u)" -ne 0 ]; then sudo_if_needed=(sudo); fi

export DEBIAN_FRONTEND=noninteractive
"${sudo_if_needed[@]}" apt-get update -qq
"${sudo_if_needed[@]}" apt-get install -y -qq --no-install-recommends "${packages[@]}"
