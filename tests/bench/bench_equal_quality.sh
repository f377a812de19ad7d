#!/usr/bin/env bash
# Equal quality (issue 14): how long `method path` needs to reach the mean CIELAB Delta E that thrifty reaches, both
# measured against one high-sample path reference of the same scene and size. Thrifty's time is a whole render
# (parse, solve, gather), since path needs no solution; brute is shown beside it. Path runs at doubling sample
# counts until its error is below thrifty's; the sample count and time of equal error are interpolated between
# the two runs that bracket it (log Delta E linear in log spp, time linear in spp).
#   [THRIFTY=path/to/thrifty] tests/bench/bench_equal_quality.sh [--size WxH] [--ref-spp N] [--out DIR] [SCENE]
# Defaults: scenes/cornell-box.scene at 256x256, a 4096-sample reference, DIR /tmp/thrifty-equal-quality.
# docs/performance.md ("Equal quality") holds what it printed. Seconds are wall clock: on a shared machine, read
# them with the load average it prints.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
thrifty=${THRIFTY:-"$root/build/thrifty"}
size=256x256
ref_spp=4096
out=/tmp/thrifty-equal-quality
scene="$root/scenes/cornell-box.scene"
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size=$2; shift 2 ;;
    --ref-spp) ref_spp=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) scene=$1; shift ;;
  esac
done
mkdir -p "$out"
width=${size%x*}
height=${size#*x}
base=$(basename "$scene" .scene)

seconds=0
render() {  # render NAME METHOD [--set ...]: sets $seconds
  local name=$1 method=$2 start end
  shift 2
  start=$(date +%s.%N)
  "$thrifty" render "$scene" -o "$out/$name.exr" --quiet --set "image.width=$width" --set "image.height=$height" \
    --set "gather.method=$method" "$@"
  end=$(date +%s.%N)
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }')
}

delta_e() {  # mean Delta E of image NAME against the reference
  "$thrifty" compare "$out/$1.exr" "$out/$base-ref.exr" | awk '/Delta E mean/ { print $4 }'
}

load() { awk '{ print $1 }' /proc/loadavg; }

echo "scene $base, $size, reference $ref_spp spp; load average at start $(load)"
render "$base-ref" path --set "gather.path_samples=$ref_spp" --seed 1
echo "reference: $seconds s"
echo
echo "| run | seconds | mean Delta E | load |"
echo "|---|---|---|---|"
render "$base-thrifty" thrifty
thrifty_s=$seconds
thrifty_e=$(delta_e "$base-thrifty")
echo "| thrifty (the scene's settings) | $thrifty_s | $thrifty_e | $(load) |"
render "$base-brute" brute
echo "| brute (the scene's settings) | $seconds | $(delta_e "$base-brute") | $(load) |"

prev_spp=0 prev_s=0 prev_e=0 found=""
spp=16
while [ "$spp" -lt "$ref_spp" ]; do
  render "$base-path-$spp" path --set "gather.path_samples=$spp" --seed 2
  e=$(delta_e "$base-path-$spp")
  echo "| path $spp spp | $seconds | $e | $(load) |"
  if awk -v e="$e" -v t="$thrifty_e" 'BEGIN { exit !(e <= t) }'; then
    if [ "$prev_spp" -gt 0 ]; then
      found=$(awk -v s0="$prev_spp" -v t0="$prev_s" -v e0="$prev_e" -v s1="$spp" -v t1="$seconds" -v e1="$e" \
                  -v target="$thrifty_e" -v ts="$thrifty_s" 'BEGIN {
        f = (log(target) - log(e0)) / (log(e1) - log(e0));
        s = exp(log(s0) + f * (log(s1) - log(s0)));
        t = t0 + (s - s0) / (s1 - s0) * (t1 - t0);
        printf "path reaches thrifty'"'"'s %.3f at about %.0f spp in %.2f s: thrifty takes %.3f of that time", target, s, t, ts / t }')
    else
      found="path's first run ($spp spp) is already below thrifty's error"
    fi
    break
  fi
  prev_spp=$spp prev_s=$seconds prev_e=$e
  spp=$((spp * 2))
done
echo
echo "${found:-path did not reach thrifty's error below the reference's sample count}"
