#!/usr/bin/env bash
# MPI tiles: the library hall rendered by 1 process and by `mpirun -n 2` (one thread each), from one solution
# file, and the serial part an Amdahl model needs: parse, solve, encode and broadcast of the solution, and each
# rank's preparation (its own parse, geometry, decode, visible pass and final-gather set-up). Prints one table;
# docs/performance.md ("MPI tiles") holds what it printed and the model built from it.
#   [THRIFTY=path/to/thrifty] tests/bench/bench_mpi.sh [--size WxH] [--variant NAME] [--out DIR]
# Defaults: 320x240, variant fast (N = 100, jnd 3), DIR /tmp/thrifty-mpi. Root may run mpirun (CI runs as root).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
thrifty=${THRIFTY:-"$root/build/thrifty"}
size=320x240
variant=fast
out=/tmp/thrifty-mpi
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size=$2; shift 2 ;;
    --variant) variant=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "bench_mpi: unknown argument $1" >&2; exit 2 ;;
  esac
done
command -v mpirun >/dev/null || { echo "bench_mpi: needs mpirun (Debian openmpi-bin)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
width=${size%x*}
height=${size#*x}
scene="$root/scenes/library.scene"
common=(--variant "$variant" --threads 1 -q --set "image.width=$width" --set "image.height=$height")

echo "bench_mpi: solving $scene (one thread)" >&2
start=$(date +%s.%N)
"$thrifty" solve "$scene" --variant "$variant" --threads 1 -q -o "$out/library.sol"
solve=$(echo "$(date +%s.%N) - $start" | bc)

run() {  # run RANKS: one render from the solution file; prints its wall seconds
  local ranks=$1 t0 t1
  t0=$(date +%s.%N)
  if [ "$ranks" -eq 1 ]; then
    "$thrifty" render "$scene" --solution "$out/library.sol" "${common[@]}" -o "$out/r1.exr"
  else
    mpirun -n "$ranks" --oversubscribe "$thrifty" render "$scene" --solution "$out/library.sol" "${common[@]}" \
      -o "$out/r$ranks.exr"
  fi
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}

wall1=$(run 1)
wall2=$(run 2)
"$thrifty" compare "$out/r1-$variant.exr" "$out/r2-$variant.exr" | grep RMSE

python3 - "$out/r1-$variant.stats.json" "$out/r2-$variant.stats.json" "$solve" "$wall1" "$wall2" <<'PY'
import json, sys
one, two = (json.load(open(p)) for p in sys.argv[1:3])
solve, wall1, wall2 = (float(x) for x in sys.argv[3:6])
g = lambda s, k: s.get(k, 0.0)
print(f"library {one['image.width']} x {one['image.height']}, solve (1 thread) {solve:.2f} s, "
      f"{two['solution.file_bytes'] / 1e6:.1f} MB solution")
print("| ranks | wall | parse | load | encode | broadcast | gather | per rank: prepare / busy / tiles |")
print("|---|---|---|---|---|---|---|---|")
print(f"| 1 | {wall1:.2f} | {g(one, 'time.parse'):.2f} | {g(one, 'time.solution.load'):.2f} | - | - | "
      f"{g(one, 'time.gather'):.2f} | visible {g(one, 'time.gather.visible'):.2f} + preparation "
      f"{g(one, 'time.gather.push') + g(one, 'time.gather.vertex') + g(one, 'time.gather.classify'):.2f} |")
ranks = int(two["mpi.ranks"])
per = "; ".join(f"{g(two, f'time.mpi.rank{r}.prepare'):.2f} / {g(two, f'time.mpi.rank{r}.busy'):.2f} / "
                f"{int(g(two, f'mpi.rank{r}.tiles'))}" for r in range(ranks))
print(f"| {ranks} | {wall2:.2f} | {g(two, 'time.parse'):.2f} | {g(two, 'time.solution.load'):.2f} | "
      f"{g(two, 'time.mpi.encode'):.2f} | {g(two, 'time.mpi.broadcast'):.3f} | {g(two, 'time.gather'):.2f} | {per} |")
print(f"broadcast {two['mpi.broadcast_bytes'] / 1e6:.1f} MB in {g(two, 'time.mpi.broadcast'):.3f} s; "
      f"gather speed-up {g(one, 'time.gather') / max(1e-9, g(two, 'time.gather')):.2f}")
PY
