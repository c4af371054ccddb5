#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz in build-sanitize/ (clang, ASan, UBSan;
# scripts/sanitized-build.sh) and runs them for SECONDS in all (default 120): three quarters for
# fuzz_loader, the rest for fuzz_expression. Inputs that crash, hang (10 s), leak or use more than 2 GB are written to
# build-sanitize/fuzz/findings/, and the script then exits non-zero.
#   bash scripts/fuzz.sh        # 2 minutes, as CI runs it
#   bash scripts/fuzz.sh 600    # 10 minutes
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-120}"

bash scripts/sanitized-build.sh fuzz_loader fuzz_expression

# The corpus keeps what earlier runs found; the seeds are copied in afresh each time, so a new
# or changed diagram in the repository is always among them.
work=build-sanitize/fuzz
mkdir -p "$work/corpus/loader" "$work/corpus/expression" "$work/findings"
for file in diagrams/*/*.xml models/*.xml tests/loader/data/*/*.xml tests/fuzz/seeds/*.xml; do
  cp "$file" "$work/corpus/loader/seed_${file//\//_}"
done
# Every value="..." of the diagrams and models is an expression as a diagram writes it.
grep -ohE ' value="[^"]*"' diagrams/*/*.xml models/*.xml | sed -E 's/^ value="(.*)"$/\1/' |
  sort -u | awk -v dir="$work/corpus/expression" \
    '{ file = dir "/seed_" NR; printf "%s", $0 > file; close(file) }'

status=0
run() {
  local target="$1" time="$2" max_len="$3" dict="$4"
  echo "== $target for ${time}s"
  "build-sanitize/tests/fuzz/$target" "$work/corpus/${target#fuzz_}" -dict="$dict" \
    -max_total_time="$time" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$work/findings/$target-" -print_final_stats=1 || status=1
}
run fuzz_loader $((seconds * 3 / 4)) 65536 tests/fuzz/diagram.dict
run fuzz_expression $((seconds - seconds * 3 / 4)) 4096 tests/fuzz/expression.dict

if [ "$status" -ne 0 ]; then
  echo "fuzz.sh: findings in $work/findings/:" >&2
  ls -l "$work/findings" >&2
fi
exit "$status"
