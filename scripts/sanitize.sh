#!/usr/bin/env bash
# Builds blocksim with clang, AddressSanitizer (which brings LeakSanitizer on Linux) and
# UndefinedBehaviorSanitizer in build-sanitize/ (scripts/sanitized-build.sh), then runs every
# test under them. Any report fails the run; leaks inside Mesa are suppressed by
# tests/sanitizers/lsan.supp.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"

# The build itself runs the test binaries (GoogleTest's test discovery), so the options are set
# for it as well. Leak checking is ASan's default on Linux; it is spelled out all the same.
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1"
ASAN_OPTIONS+=":check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
# Mesa's llvmpipe renders on worker threads that it never joins; LeakSanitizer's check at exit,
# which stops every thread, then crashed now and then ("Tracer caught signal 11") in a run that
# drew figures. With no worker threads llvmpipe draws on the calling thread.
export LP_NUM_THREADS=0
# Nor a shader disk cache: Mesa writes it from a thread of its own, which may still be busy when a
# process that drew one figure exits, and LeakSanitizer's tracer crashed on such a process in a
# clean CI run (RunTest.QuietPrintsNothing, twice, while it passed on a machine whose cache was
# already full).
export MESA_SHADER_CACHE_DISABLE=true

bash scripts/sanitized-build.sh
# A test that fails is run once more: LeakSanitizer's own tracer can crash at a process's exit
# ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal error") after the test
# itself passed. A real finding of a sanitizer is deterministic and fails both runs.
ctest --test-dir build-sanitize --output-on-failure -j2 --repeat until-pass:2
