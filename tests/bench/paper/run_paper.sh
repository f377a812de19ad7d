#!/usr/bin/env bash
# Reruns the paper's Table 1 (samples per pixel), Table 2 (time split) and Fig. 5 (fine vs coarse HR input, vertex
# vs link oracle, error against a path reference) with the `thrifty` binary on the scenes in scenes/, then writes
# docs/results.md and its pictures (docs/results/*.png). Ratios to brute on the same run are the headline.
#
# Usage: tests/bench/paper/run_paper.sh BUILD_DIR OUT_DIR [DOCS_DIR]
#   BUILD_DIR holds the thrifty binary; OUT_DIR gets every render (.exr, .stats.json, -samples.exr) and the
#   assembled results.md; DOCS_DIR (default: docs/ of the source tree) gets results.md and results/*.png.
# Needs oiiotool (openimageio-tools, installed by cmake/setup.sh) for the PNGs. Environment: THREADS (default 2),
#   WIDTH (default 160: image width of the Table 1/2 renders, height from the scene's aspect), FIG5_WIDTH (default
#   200), PATH_SAMPLES (default 4096: the Fig. 5 reference), SCENES (default: those of the paper that exist,
#   office work-and-rest library table, then candle cornell-box).
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 BUILD_DIR OUT_DIR [DOCS_DIR]" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/../../.." && pwd)
thrifty=$(cd "$1" && pwd)/thrifty
out=$2
docs=${3:-$root/docs}
threads=${THREADS:-2}
width=${WIDTH:-160}
fig5_width=${FIG5_WIDTH:-200}
path_samples=${PATH_SAMPLES:-4096}
[ -x "$thrifty" ] || { echo "$0: no thrifty binary in $1" >&2; exit 2; }
mkdir -p "$out" "$docs/results"
out=$(cd "$out" && pwd)
log=$out/run.log
: >"$log"
started=$(date +%s)

# --- helpers --------------------------------------------------------------------------------------------------

# stat_of FILE KEY: the value of KEY in a flat stats.json (one "key": value per line), or 0.
stat_of() {
  local v
  v=$(sed -n "s/^  \"$2\": \([^,]*\),\{0,1\}\$/\1/p" "$1")
  echo "${v:-0}"
}

# calc EXPRESSION: floating-point arithmetic (awk), printed with the given printf format (default %.2f).
calc() { awk "BEGIN { printf \"${2:-%.2f}\", $1 }"; }

# setting SCENE KEY: the value in force of a setting, as `thrifty check` prints it.
setting() {
  "$thrifty" check "$1" | awk -v key="$2" '{ k = ($1 == "*") ? $2 : $1; v = ($1 == "*") ? $3 : $2 } k == key { print v }'
}

# render NAME SCENE ARGS...: renders to OUT/NAME.exr (plus .stats.json and -samples.exr), logs its wall time.
render() {
  local name=$1 scene=$2
  shift 2
  local t0 t1
  t0=$(date +%s.%N)
  "$thrifty" render "$scene" -o "$out/$name.exr" --samples-image --quiet --threads "$threads" "$@" >>"$log" 2>&1
  t1=$(date +%s.%N)
  printf '  %-24s %-40s %7.1f s\n' "$name" "$*" "$(calc "$t1 - $t0" %.1f)" | tee -a "$log" >&2
}

# delta_e A B DIFF: "mean p99" CIELAB Delta E of B against A; writes |A - B| x 10 to DIFF.
delta_e() {
  "$thrifty" compare "$1" "$2" --diff "$3" --scale 10 |
    awk '/Delta E mean/ { m = $4 } /Delta E 99th/ { p = $5 } END { printf "%s %s", m, p }'
}

# to_png EXR PNG [EXPOSURE]: the image as 8-bit sRGB display values (exposure, clamped), like thrifty's PNG writer.
to_png() {
  oiiotool "$1" --mulc "${3:-1}" --colorconvert linear sRGB -d uint8 -o "$2"
}

# size SCENE WIDTH: "--set image.width=W --set image.height=H" keeping the scene's aspect ratio.
size_args() {
  local w0 h0
  w0=$(setting "$1" image.width)
  h0=$(setting "$1" image.height)
  echo "--set image.width=$2 --set image.height=$(calc "$2 * $h0 / $w0" %.0f)"
}

# --- Table 1 and Table 2 --------------------------------------------------------------------------------------

scenes=${SCENES:-"office work-and-rest library table candle cornell-box"}
table1=$out/table1.md
table2=$out/table2.md
echo "| scene | method | N | vis / pixel | ff / pixel | vis / N | ff / N | vis / brute | gather s / brute |" >"$table1"
echo "|---|---|---|---|---|---|---|---|---|" >>"$table1"
echo "| scene | method | HR s | push s | classify s | vertex s | vis cpu s | ff cpu s | rest cpu s | gather wall s | vis share | overhead share |" >"$table2"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|" >>"$table2"
scene_list=$out/scenes.md
echo "| scene | input triangles | leaf triangles | links | image | N |" >"$scene_list"
echo "|---|---|---|---|---|---|" >>"$scene_list"

for name in $scenes; do
  file=$root/scenes/$name.scene
  [ -f "$file" ] || { echo "skipping $name: no scenes/$name.scene" | tee -a "$log" >&2; continue; }
  echo "$name" >&2
  # shellcheck disable=SC2046
  size=$(size_args "$file" "$width")
  n=$(setting "$file" gather.samples)
  for m in brute vertex link; do
    if [ "$m" = brute ]; then set_m="--set gather.method=brute"; else set_m="--set gather.method=thrifty --set gather.oracle=$m"; fi
    # shellcheck disable=SC2086
    render "t-$name-$m" "$file" $size $set_m || { echo "  $name $m failed" >&2; continue 2; }
  done
  b=$out/t-$name-brute.stats.json
  echo "| $name | $(stat_of "$b" input.triangles) | $(stat_of "$b" solution.leaf_triangles) | $(stat_of "$b" solution.links) | $(stat_of "$b" image.width) x $(stat_of "$b" image.height) | $n |" >>"$scene_list"
  for m in brute vertex link; do
    s=$out/t-$name-$m.stats.json
    vis=$(stat_of "$s" gather.avg_vis_samples)
    ff=$(stat_of "$s" gather.avg_ff_samples)
    gw=$(stat_of "$s" time.gather)
    label=$m; [ "$m" = brute ] || label="thrifty ($m)"
    echo "| $name | $label | $n | $(calc "$vis" %.1f) | $(calc "$ff" %.1f) | $(calc "100 * $vis / $n" %.0f)% | $(calc "100 * $ff / $n" %.0f)% | $(calc "$vis / $(stat_of "$b" gather.avg_vis_samples)" %.3f) | $(calc "$gw / $(stat_of "$b" time.gather)" %.3f) |" >>"$table1"
    vcpu=$(stat_of "$s" time.gather.vis)
    fcpu=$(stat_of "$s" time.gather.ff)
    rcpu=$(stat_of "$s" time.gather.rest)
    echo "| $name | $label | $(calc "$(stat_of "$s" time.hr.total)") | $(calc "$(stat_of "$s" time.gather.push)") | $(calc "$(stat_of "$s" time.gather.classify)") | $(calc "$(stat_of "$s" time.gather.vertex)") | $(calc "$vcpu") | $(calc "$fcpu") | $(calc "$rcpu") | $(calc "$gw") | $(calc "100 * $vcpu / $threads / ($gw > 0 ? $gw : 1)" %.0f)% | $(calc "100 - 100 * ($vcpu + $fcpu) / $threads / ($gw > 0 ? $gw : 1)" %.0f)% |" >>"$table2"
  done
done

# --- Fig. 5 ---------------------------------------------------------------------------------------------------

fig5_scene=$root/scenes/table.scene
[ -f "$fig5_scene" ] || fig5_scene=$root/tests/bench/paper/fig4.scene
echo "fig. 5 on $(basename "$fig5_scene")" >&2
size=$(size_args "$fig5_scene" "$fig5_width")
n5=$(setting "$fig5_scene" gather.samples)
# shellcheck disable=SC2086
{
  render fig5 "$fig5_scene" $size                                     # fine HR, vertex oracle (Fig. 5 left)
  render fig5 "$fig5_scene" $size --variant link                      # fine HR, link oracle (middle)
  render fig5 "$fig5_scene" $size --variant coarse                    # coarse HR, vertex oracle (right)
  render fig5 "$fig5_scene" $size --variant exact                     # fine HR, brute
  render fig5-brute "$fig5_scene" $size --variant coarse --set gather.method=brute
  render fig5 "$fig5_scene" $size --variant reference --set gather.path_samples="$path_samples"
  render fig5-seed2 "$fig5_scene" $size --variant reference --set gather.path_samples="$path_samples" --seed 1001
}
ref=$out/fig5-reference.exr
noise=$(delta_e "$ref" "$out/fig5-seed2-reference.exr" "$out/fig5-noise-diff10.png")
fig5=$out/fig5.md
echo "| column | HR | method | vis / pixel | ff / pixel | gather s | gather s / brute | vis / brute | overhead share | Delta E mean | Delta E p99 |" >"$fig5"
echo "|---|---|---|---|---|---|---|---|---|---|---|" >>"$fig5"
fig5_row() {  # LABEL HR METHOD STEM BRUTE_STEM
  local s=$out/$4.stats.json b=$out/$5.stats.json de
  de=$(delta_e "$ref" "$out/$4.exr" "$out/$4-diff10.png")
  local gw vcpu fcpu
  gw=$(stat_of "$s" time.gather)
  vcpu=$(stat_of "$s" time.gather.vis)
  fcpu=$(stat_of "$s" time.gather.ff)
  echo "| $1 | $2 | $3 | $(calc "$(stat_of "$s" gather.avg_vis_samples)" %.1f) | $(calc "$(stat_of "$s" gather.avg_ff_samples)" %.1f) | $(calc "$gw") | $(calc "$gw / $(stat_of "$b" time.gather)" %.3f) | $(calc "$(stat_of "$s" gather.avg_vis_samples) / $(stat_of "$b" gather.avg_vis_samples)" %.3f) | $(calc "100 - 100 * ($vcpu + $fcpu) / $threads / $gw" %.0f)% | ${de% *} | ${de#* } |" >>"$fig5"
}
fig5_row left fine "thrifty (vertex)" fig5 fig5-exact
fig5_row middle fine "thrifty (link)" fig5-link fig5-exact
fig5_row right coarse "thrifty (vertex)" fig5-coarse fig5-brute-coarse
fig5_row "-" fine brute fig5-exact fig5-exact
fig5_row "-" coarse brute fig5-brute-coarse fig5-brute-coarse

# --- pictures and docs/results.md -----------------------------------------------------------------------------

pics=$docs/results
rm -f "$pics"/fig5-*.png  # the fig4-*.png beside them come from tests/bench/bench_gather
exposure=$(setting "$fig5_scene" image.exposure)
to_png "$ref" "$pics/fig5-reference.png" "$exposure"
for stem in fig5 fig5-link fig5-coarse fig5-exact; do
  to_png "$out/$stem.exr" "$pics/$stem.png" "$exposure"
  cp "$out/$stem-diff10.png" "$pics/$stem-diff10.png"
  to_png "$out/$stem-samples.exr" "$pics/$stem-samples.png" 1
done
cp "$out/fig5-noise-diff10.png" "$pics/fig5-noise-diff10.png"

elapsed=$(( $(date +%s) - started ))
results=$out/results.md
{
  echo "# Results: the paper's Table 1, Table 2 and Fig. 5, rerun"
  echo
  echo "Produced by \`tests/bench/paper/run_paper.sh\` on $(date -u +%Y-%m-%d), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')), $threads threads, Release build; whole run $elapsed s. The machine was shared with other jobs, so seconds are noisy: the ratios to brute on the same run are the headline."
  echo
  echo "Samples are per pixel of the whole image (background pixels count 0); vis = shadow rays at the shading points (the vertex pass's rays are not included), ff = form-factor evaluations. vis/ff/rest cpu seconds are summed over the threads; the shares divide by threads x gather wall time. Overhead = everything but visibility and form-factor sampling (the paper's definition), including the constructor (push, vertex, classify) and the primary rays."
  echo
  echo "## Scenes"
  echo
  cat "$scene_list"
  echo
  echo "## Table 1: samples per pixel"
  echo
  cat "$table1"
  echo
  echo "## Table 2: time split (seconds)"
  echo
  cat "$table2"
  echo
  echo "## Fig. 5: fine vs coarse HR input, vertex vs link oracle, against a path reference"
  echo
  echo "Scene \`$(realpath --relative-to="$root" "$fig5_scene")\`, N = $n5, $(stat_of "$out/fig5.stats.json" image.width) x $(stat_of "$out/fig5.stats.json" image.height). Coarse HR: the scene's \"coarse\" variant. Reference: path tracer, $path_samples samples per pixel; its own noise, Delta E against a second reference of another seed: mean ${noise% *}, p99 ${noise#* }."
  echo
  cat "$fig5"
  echo
  echo "| | fine, vertex (left) | fine, link (middle) | coarse, vertex (right) | fine, brute |"
  echo "|---|---|---|---|---|"
  echo "| image | ![](results/fig5.png) | ![](results/fig5-link.png) | ![](results/fig5-coarse.png) | ![](results/fig5-exact.png) |"
  echo "| difference x10 | ![](results/fig5-diff10.png) | ![](results/fig5-link-diff10.png) | ![](results/fig5-coarse-diff10.png) | ![](results/fig5-exact-diff10.png) |"
  echo "| samples (red vis, green ff, / N) | ![](results/fig5-samples.png) | ![](results/fig5-link-samples.png) | ![](results/fig5-coarse-samples.png) | ![](results/fig5-exact-samples.png) |"
  echo
  echo "Reference: ![](results/fig5-reference.png) its noise x10 (two seeds): ![](results/fig5-noise-diff10.png)"
  if [ -f "$root/tests/bench/paper/notes.md" ]; then echo; cat "$root/tests/bench/paper/notes.md"; fi
} >"$results"
cp "$results" "$docs/results.md"
echo "wrote $docs/results.md and $pics/ in $elapsed s" >&2
