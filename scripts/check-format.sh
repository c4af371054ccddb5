#!/usr/bin/env bash
# Fails if a C++ file differs from what clang-format (the repository's .clang-format) makes of it.
# Checks the files changed since BASE (default: every tracked C++ file, which the tree keeps
# formatted, so a change cannot slip in unformatted).
# Usage: scripts/check-format.sh [BASE]
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -gt 0 ]; then
  mapfile -t files < <(git diff --name-only --diff-filter=d "$1" -- '*.cc' '*.h')
else
  mapfile -t files < <(git ls-files '*.cc' '*.h')
fi
if [ ${#files[@]} -eq 0 ]; then
  echo "check-format: no C++ files to check"
  exit 0
fi
clang-format --dry-run --Werror "${files[@]}"
echo "check-format: ${#files[@]} files formatted"
