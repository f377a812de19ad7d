#!/usr/bin/env bash
# The truth table: every method against a high-sample `path` image of the same scene at the same size. For each
# scene and method it prints the mean radiance (Rec. 709 luminance) over path's, the mean and 99th-percentile
# CIELAB Delta E (thrifty compare), and the seconds.
# docs/results.md holds what it printed.
#   [THRIFTY=path/to/thrifty] tests/bench/bench_truth.sh [--size WxH] [--spp N] [--out DIR] [SCENE...]
# Defaults: 80x60, 1024 spp (64 bounces), DIR /tmp/thrifty-truth, the scenes in scenes/ and the furnaces of the tests.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
thrifty=${THRIFTY:-"$root/build/thrifty"}
size=80x60
spp=1024
out=/tmp/thrifty-truth
scenes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size=$2; shift 2 ;;
    --spp) spp=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) scenes+=("$1"); shift ;;
  esac
done
if [ ${#scenes[@]} -eq 0 ]; then
  scenes=("$root"/scenes/*.scene "$root"/tests/unit/gather/data/furnace-furnished.scene
          "$root"/tests/unit/gather/data/furnace-bookcase.scene)
fi
command -v oiiotool >/dev/null || { echo "bench_truth: needs oiiotool (Debian openimageio-tools)" >&2; exit 2; }
mkdir -p "$out"
width=${size%x*}
height=${size#*x}

mean_of() {  # Rec. 709 luminance of the image's mean colour
  oiiotool "$1" --printstats 2>/dev/null | awk '/Stats Avg/ { printf "%.5f", 0.2126 * $3 + 0.7152 * $4 + 0.0722 * $5 }'
}

render() {  # render SCENE NAME METHOD [--set ...]: the image path; the seconds go to $out/NAME.seconds
  local scene=$1 name=$2 method=$3
  shift 3
  local image="$out/$name.exr" start end
  start=$(date +%s.%N)
  "$thrifty" render "$scene" -o "$image" --quiet --set "image.width=$width" --set "image.height=$height" \
    --set "gather.method=$method" "$@"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }' > "$out/$name.seconds"
}

echo "| scene | method | mean / path | mean Delta E | p99 Delta E | seconds |"
echo "|---|---|---|---|---|---|"
for scene in "${scenes[@]}"; do
  base=$(basename "$scene" .scene)
  # The reference runs to 64 bounces, as it did when the default was 16 (which lost 1.9% of a room of reflectance
  # 0.78 in the tail); the default is 256 since, and 64 keeps the table comparable with docs/results.md.
  render "$scene" "$base-path" path --set "gather.path_samples=$spp" --set gather.path_depth=64
  path_mean=$(mean_of "$out/$base-path.exr")
  echo "| $base | path ($spp spp) | mean $path_mean | | | $(cat "$out/$base-path.seconds") |"
  for method in radiosity brute thrifty-link thrifty-vertex; do
    case "$method" in
      thrifty-link) render "$scene" "$base-$method" thrifty --set gather.oracle=link ;;
      thrifty-vertex) render "$scene" "$base-$method" thrifty --set gather.oracle=vertex ;;
      *) render "$scene" "$base-$method" "$method" ;;
    esac
    m=$(mean_of "$out/$base-$method.exr")
    cmp=$("$thrifty" compare "$out/$base-path.exr" "$out/$base-$method.exr")
    de=$(echo "$cmp" | awk '/Delta E mean/ { print $4 }')
    p99=$(echo "$cmp" | awk '/Delta E 99th/ { print $5 }')
    ratio=$(awk -v a="$m" -v b="$path_mean" 'BEGIN { printf "%.4f", a / b }')
    echo "| $base | $method | $ratio | $de | $p99 | $(cat "$out/$base-$method.seconds") |"
  done
done
