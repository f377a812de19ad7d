#!/usr/bin/env bash
# Builds thrifty with AddressSanitizer and UndefinedBehaviorSanitizer (RelWithDebInfo) and runs the unit tests
# there: any leak, bad access or undefined behaviour fails the test that causes it.
# Usage: tests/sanitize.sh [build-dir, default build-asan next to the sources]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=${1:-"$root/build-asan"}

start=$(date +%s)
cmake -S "$root" -B "$build" -G Ninja -DTHRIFTY_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" --parallel "$(nproc)"
built=$(date +%s)

# Leaks inside third-party libraries (assimp's OBJ reader on malformed input) are suppressed by tests/lsan.supp,
# which names third-party libraries only.
export ASAN_OPTIONS=detect_leaks=1
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
status=0
ctest --test-dir "$build" -L unit --output-on-failure -j "$(nproc)" --timeout 300 || status=$?
echo "sanitize.sh: build $((built - start)) s, tests $(($(date +%s) - built)) s, ctest status $status"
exit "$status"
