#!/usr/bin/env bash
# MPI tiles: the library hall rendered by 1 process and by `mpirun -n K` (one thread each), from one solution
# file, and the serial part an Amdahl model needs: parse, solve, encode and broadcast of the solution, each rank's
# preparation (its own parse, geometry, decode, visible pass and final-gather set-up), its share of the final
# gather's preparation and the exchange of the shares. Prints two tables; docs/performance.md ("MPI tiles") holds
# what it printed and the model built from it.
#   [THRIFTY=path/to/thrifty] tests/bench/bench_mpi.sh [--size WxH] [--variant NAME] [--ranks K] [--out DIR]
# Defaults: 320x240, variant fast (N = 100, jnd 3), K = 2, DIR /tmp/thrifty-mpi. Root may run mpirun (CI runs as
# root). With THRIFTY_SOLUTION=FILE the solve is skipped and FILE is used (it must be of this scene and variant).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
thrifty=${THRIFTY:-"$root/build/thrifty"}
size=320x240
variant=fast
ranks=2
out=/tmp/thrifty-mpi
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size=$2; shift 2 ;;
    --variant) variant=$2; shift 2 ;;
    --ranks) ranks=$2; shift 2 ;;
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

solution=${THRIFTY_SOLUTION:-"$out/library.sol"}
solve=0
if [ -z "${THRIFTY_SOLUTION:-}" ]; then
  echo "bench_mpi: solving $scene (one thread)" >&2
  start=$(date +%s.%N)
  "$thrifty" solve "$scene" --variant "$variant" --threads 1 -q -o "$solution"
  solve=$(echo "$(date +%s.%N) - $start" | bc)
fi
echo "bench_mpi: load before the renders: $(uptime)" >&2

# Each process's CPU seconds (user + system, /usr/bin/time) in $out/cpuK.R: on a shared machine the wall time says
# little, the CPU seconds of the busiest rank say what K free cores would take.
timed=(sh -c '"$@"')
[ -x /usr/bin/time ] && timed=(sh -c '/usr/bin/time -f "%U %S" -o "$0.${OMPI_COMM_WORLD_RANK:-0}" "$@"')
run() {  # run RANKS: one render from the solution file; prints its wall seconds
  local ranks=$1 t0 t1
  t0=$(date +%s.%N)
  if [ "$ranks" -eq 1 ]; then
    "${timed[@]}" "$out/cpu1" "$thrifty" render "$scene" --solution "$solution" "${common[@]}" -o "$out/r1.exr"
  else
    mpirun -n "$ranks" --oversubscribe "${timed[@]}" "$out/cpu$ranks" "$thrifty" render "$scene" \
      --solution "$solution" "${common[@]}" -o "$out/r$ranks.exr"
  fi
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}

wall1=$(run 1)
echo "bench_mpi: load after one process: $(uptime)" >&2
wall2=$(run "$ranks")
echo "bench_mpi: load after $ranks ranks: $(uptime)" >&2
"$thrifty" compare "$out/r1-$variant.exr" "$out/r$ranks-$variant.exr" | grep RMSE

python3 - "$out/r1-$variant.stats.json" "$out/r$ranks-$variant.stats.json" "$solve" "$wall1" "$wall2" <<'PY'
import json, sys
one, two = (json.load(open(p)) for p in sys.argv[1:3])
solve, wall1, wall2 = (float(x) for x in sys.argv[3:6])
g = lambda s, k: s.get(k, 0.0)
print(f"library {one['image.width']} x {one['image.height']}, solve (1 thread) {solve:.2f} s, "
      f"{two['solution.file_bytes'] / 1e6:.1f} MB solution, {int(one.get('gather.vertices_listed', 0))} vertices "
      f"listed, {int(one.get('gather.vertices_prepared', 0))} with the vertex pass")
print(f"one process: push {g(one, 'time.gather.push'):.2f}, lists {g(one, 'time.gather.lists'):.2f}, vertex pass "
      f"{g(one, 'time.gather.vertex_pass'):.2f}, rest of vertex {g(one, 'time.gather.vertex') - g(one, 'time.gather.lists') - g(one, 'time.gather.vertex_pass'):.2f}, "
      f"classify {g(one, 'time.gather.classify'):.2f}, pixels {g(one, 'time.gather.vis'):.2f} + "
      f"{g(one, 'time.gather.ff'):.2f} + {g(one, 'time.gather.rest'):.2f} thread-s")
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
print()
print("| rank | vertices listed / vertex pass | share of the preparation | exchange (wait included) | bytes sent |")
print("|---|---|---|---|---|")
for r in range(ranks):
    k = f"mpi.rank{r}"
    print(f"| {r} | {int(g(two, k + '.vertices_listed'))} / {int(g(two, k + '.vertices_prepared'))} | "
          f"{g(two, 'time.' + k + '.share'):.2f} | {g(two, 'time.' + k + '.exchange'):.2f} | "
          f"{g(two, k + '.exchange_bytes') / 1e6:.1f} MB |")
print(f"rank 0 after the exchange: decode and drop {g(two, 'time.gather.vertex') - g(two, 'time.gather.lists') - g(two, 'time.gather.vertex_pass'):.2f} s, "
      f"classify (its share) {g(two, 'time.gather.classify'):.2f} s; both exchanges on rank 0 "
      f"{g(two, 'time.mpi.exchange'):.2f} s")
import os
def cpu(path):
    return sum(float(x) for x in open(path).read().split()[-2:]) if os.path.exists(path) else float("nan")
out = os.path.dirname(sys.argv[1])
cpus = [cpu(f"{out}/cpu{ranks}.{r}") for r in range(ranks)]
print(f"CPU seconds (user + system): one process {cpu(out + '/cpu1.0'):.2f}; " +
      ", ".join(f"rank {r} {c:.2f}" for r, c in enumerate(cpus)) +
      f"; one process / busiest rank {cpu(out + '/cpu1.0') / max(cpus):.2f}")
print(f"broadcast {two['mpi.broadcast_bytes'] / 1e6:.1f} MB in {g(two, 'time.mpi.broadcast'):.3f} s; exchange "
      f"{g(two, 'mpi.exchange_bytes') / 1e6:.1f} MB; "
      f"gather speed-up {g(one, 'time.gather') / max(1e-9, g(two, 'time.gather')):.2f}, "
      f"wall {wall1 / max(1e-9, wall2):.2f}")
PY
