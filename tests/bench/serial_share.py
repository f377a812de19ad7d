#!/usr/bin/env python3
"""The serial share of a one-thread solver profile (Amdahl's bound on the thread scaling).

Usage: perf record -F 200 --call-graph dwarf,16384 -o P.data build/tests/bench/bench_solver --threads-scaling
           --skip-library --threads 1
       perf script -i P.data | tests/bench/serial_share.py

A sample counts as parallel when its stack holds a TBB task frame (the body of a parallel_for or a task),
serial when it reaches thrifty::solver::solve without one, and 'other' otherwise (scene set-up, or a stack
that could not be unwound to main). Prints the shares and the serial functions with the most samples."""
import collections
import sys


def samples(lines):
    stack = []
    for line in lines:
        line = line.rstrip("\n")
        if not line.strip():
            if stack:
                yield stack
            stack = []
        elif line.startswith("\t") or line.startswith(" "):
            parts = line.strip().split(" ", 1)
            name = parts[1] if len(parts) > 1 else parts[0]
            stack.append(name.rsplit(" (", 1)[0].split("+0x")[0])
    if stack:
        yield stack


TASK_FRAMES = ("tbb::detail::d1::start_for", "tbb::detail::d1::function_invoker", "tbb::detail::d1::start_reduce",
               "quick_sort")


def main():
    counts = collections.Counter()
    serial_top = collections.Counter()
    for stack in samples(sys.stdin):
        parallel = any(any(t in f for t in TASK_FRAMES) for f in stack)
        in_solve = any(f == "thrifty::solver::solve" for f in stack)
        reaches_main = any(f == "main" for f in stack)
        if in_solve:
            kind = "parallel" if parallel else "serial"
        elif reaches_main:
            kind = "other"  # scene set-up, geometry, the benchmark itself
        else:
            # The unwinder gave up (deep recursion, code without unwind tables): a task frame still marks it.
            kind = "cut parallel" if parallel else "cut"
        counts[kind] += 1
        if kind == "serial":
            # The innermost frame of the solver's own code names the serial step.
            own = next((f for f in stack if "thrifty::solver::" in f), stack[0])
            serial_top[own] += 1
    total = sum(counts.values())
    solve = counts["parallel"] + counts["serial"]
    print(f"samples {total}: in solve {solve} (parallel {counts['parallel']}, serial {counts['serial']}); stacks cut "
          f"short {counts['cut parallel'] + counts['cut']} (of them in a task {counts['cut parallel']}); other "
          f"{counts['other']}")
    if solve:
        s = counts["serial"] / solve
        print(f"serial share of the solve: {100 * s:.1f}%; Amdahl bound on 2 threads: {1 / (s + (1 - s) / 2):.2f}x")
        cut = counts["cut"] + counts["cut parallel"]
        s_all = (counts["serial"] + counts["cut"]) / (solve + cut)
        print(f"counting every short stack outside a task as serial: {100 * s_all:.1f}%, bound "
              f"{1 / (s_all + (1 - s_all) / 2):.2f}x")
    for name, n in serial_top.most_common(12):
        print(f"  {100 * n / max(solve, 1):5.1f}%  {name[:150]}")


main()
