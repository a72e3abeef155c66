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
  # The longest first, so that the side-by-side runs below end together.
  tests=(test_mc test_decelerator test_fuzz test_verification test_io)
  for d in tests/*/ verification/; do
    name=$(basename "$d")
    compgen -G "$d*_test.cc" >/dev/null || continue
    [[ " ${tests[*]} " == *" test_$name "* ]] || tests+=("test_$name")
  done
fi
# The tests and the decel binary the CLI tests run; not the Python module.
cmake --build "$build" -j "$jobs" --target decel "${tests[@]}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The executables run side by side, $jobs at a time (most of them use one core), each into its
# own log; the log of one that fails is printed.
logs=$(mktemp -d)
run_one() {
  local t=$1 start=$SECONDS
  if (cd "$build" && "./$t" --gtest_brief=1) >"$logs/$t.log" 2>&1; then
    echo "sanitize: $t passed in $((SECONDS - start)) s"
  else
    cat "$logs/$t.log" >&2
    echo "sanitize: $t FAILED" >&2
    return 1
  fi
}
export -f run_one
export build logs
status=0
printf '%s\n' "${tests[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}' || status=1
rm -rf "$logs"
exit $status
