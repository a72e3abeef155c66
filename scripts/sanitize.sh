#!/usr/bin/env bash
# Builds the `sanitize` preset (CMakePresets.json: -O1, asserts on, -fsanitize=address,undefined
# -fno-sanitize-recover=all) and runs every C++ test executable under it: any memory error,
# leak or undefined behaviour fails the test that hits it. Exit status 0 when all pass.
#
#   scripts/sanitize.sh [TEST_EXECUTABLE...]   (default: all of them)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-$(nproc)}"
build=build/sanitize
cmake --preset sanitize >/dev/null
if [[ $# -gt 0 ]]; then
  tests=("$@")
else
  tests=()
  for d in tests/*/ verification/; do
    name=$(basename "$d")
    compgen -G "$d*_test.cc" >/dev/null || continue
    tests+=("test_$name")
  done
fi
# The tests and the decel binary the CLI tests run; not the Python module.
cmake --build "$build" -j "$jobs" --target decel "${tests[@]}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for t in "${tests[@]}"; do
  start=$SECONDS
  if (cd "$build" && "./$t" --gtest_brief=1); then
    echo "sanitize: $t passed in $((SECONDS - start)) s"
  else
    echo "sanitize: $t FAILED" >&2
    status=1
  fi
done
exit $status
