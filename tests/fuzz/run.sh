#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan, coverage on the libraries under test) and runs each for a
# bounded time, one after the other. Every crash, hang (> 2 s, THRIFTY_FUZZ_TIMEOUT), leak or out-of-memory input is copied into
# tests/fuzz/regressions/ (named TARGET-KIND-HASH), where fuzz_regression_test replays it in the normal build.
#
# Usage: tests/fuzz/run.sh [seconds per target, default 60]
# Environment: THRIFTY_FUZZ_BUILD (build folder, default build-fuzz next to the sources, build-fuzz-fast with
#              THRIFTY_FUZZ_FAST=1),
#              THRIFTY_FUZZ_TARGETS (default "fuzz_scene_parser fuzz_mesh_file fuzz_solution_file"),
#              THRIFTY_FUZZ_FLAGS (more libFuzzer options, e.g. "-runs=1000000 -max_len=4096": stop a run at
#              10^6 executions, keep inputs at the seeds' 4 KB),
#              THRIFTY_FUZZ_TIMEOUT (seconds of wall time an input may take, default 2; raise it on a loaded
#              machine, where a starved process passes 2 s on inputs that take 0.1 s of CPU),
#              THRIFTY_FUZZ_FAST=1: LSan and UBSan (trap mode) instead of ASan and UBSan, and the targets
#              fuzz_scene_parser_glibc and fuzz_mesh_file_glibc (UBSan alone, glibc's allocator) for the long runs:
#              7 and 100 times the executions a second of the ASan build (docs/robustness.md, "Fuzzing").
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=${1:-60}
timeout=${THRIFTY_FUZZ_TIMEOUT:-2}
fast=${THRIFTY_FUZZ_FAST:-0}
if [ "$fast" = 1 ]; then
  build=${THRIFTY_FUZZ_BUILD:-"$root/build-fuzz-fast"}
  sanitizers=(-DTHRIFTY_SANITIZE=OFF
              "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,leak,undefined -fsanitize-trap=undefined -fno-omit-frame-pointer")
else
  build=${THRIFTY_FUZZ_BUILD:-"$root/build-fuzz"}
  sanitizers=(-DTHRIFTY_SANITIZE=ON -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link)
fi
targets=${THRIFTY_FUZZ_TARGETS:-"fuzz_scene_parser fuzz_mesh_file fuzz_solution_file"}
read -r -a flags <<<"${THRIFTY_FUZZ_FLAGS:-}"

if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTHRIFTY_FUZZ=ON "${sanitizers[@]}" >/dev/null
fi
# shellcheck disable=SC2086
cmake --build "$build" --target $targets

# No allocation stacks, no fill of new blocks, a small quarantine: three times the parser's executions a second
# (ASan's stack depot and the fill's page faults were half the profile); a saved input replays with full reports.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:malloc_context_size=0:max_malloc_fill_size=0:quarantine_size_mb=16}
export LSAN_OPTIONS=${LSAN_OPTIONS:-"suppressions=$root/tests/lsan.supp:print_suppressions=0"}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
found=0
for target in $targets; do
  # TARGET_glibc (THRIFTY_FUZZ_FAST=1): the same target on glibc's allocator; its findings are saved as TARGET's.
  name=${target%_glibc}
  case $name in
    fuzz_scene_parser) seeds="$here/corpus/scene"; extra=(-dict="$here/scene.dict"); suffix=.scene ;;
    fuzz_mesh_file)    seeds="$here/corpus/mesh"; extra=(); suffix=.mesh ;;
    fuzz_solution_file) seeds="$here/corpus/solution"; extra=(); suffix=.sol ;;
    *) echo "run.sh: unknown target $target" >&2; exit 2 ;;
  esac
  work="$build/fuzz/$target"
  mkdir -p "$work/corpus" "$work/artifacts"
  # The seeds are copied into the working corpus, where libFuzzer also adds what it finds: a seed that fails is
  # dropped from there after it is saved, so the next start gets past it, and one saved before is not copied.
  for seed in "$seeds"/*; do
    hash=$(sha1sum "$seed" | cut -c1-12)
    compgen -G "$here/regressions/$name-*-$hash$suffix" >/dev/null || cp -n "$seed" "$work/corpus/"
  done
  log="$work/log.txt"
  : >"$log"
  # libFuzzer stops at the first finding: start it again until the time is used up.
  end=$(($(date +%s) + seconds))
  runs=0
  before=$found
  # Ten findings are enough to fix first: a common fault would otherwise be saved again and again.
  while [ "$(date +%s)" -lt "$end" ] && [ $((found - before)) -lt 10 ]; do
    left=$((end - $(date +%s)))
    [ "$left" -ge 1 ] || break
    runs=$((runs + 1))
    set +e
    # -entropic=0: the entropic schedule's feature bookkeeping cost five times the parse itself here.
    "$build/tests/fuzz/$target" -max_total_time="$left" -timeout="$timeout" -rss_limit_mb=2048 -entropic=0 \
      -print_final_stats=1 -artifact_prefix="$work/artifacts/" "${extra[@]}" "${flags[@]}" "$work/corpus" >>"$log" 2>&1
    set -e
    for artifact in "$work"/artifacts/*; do
      [ -f "$artifact" ] || continue
      kind=${artifact##*/}
      kind=${kind%%-*}
      hash=$(sha1sum "$artifact" | cut -c1-12)
      for seed in "$work"/corpus/*; do
        [ "$(sha1sum "$seed" | cut -c1-12)" = "$hash" ] && rm -f "$seed"
      done
      if [ "$kind" != slow ]; then
        cp "$artifact" "$here/regressions/$name-$kind-$hash$suffix"
        found=$((found + 1))
        echo "run.sh: $target: $kind input saved as tests/fuzz/regressions/$name-$kind-$hash$suffix"
      fi
      rm -f "$artifact"
    done
  done
  executions=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | awk '{s += $2} END {print s + 0}')
  echo "run.sh: $target: $executions executions in $runs run(s) of ${seconds} s in all," \
       "corpus $(find "$work/corpus" -type f | wc -l) inputs; log $log"
done
echo "run.sh: $found new finding(s)"
[ "$found" -eq 0 ]
