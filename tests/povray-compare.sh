#!/usr/bin/env bash
# Renders POV-Ray scene files with thrifty and with POV-Ray 3.7 itself (Debian's `povray` package), side by side,
# and prints a Markdown table: file, thrifty loads (or its first error), thrifty seconds, POV-Ray seconds. Each file
# is rendered in its own folder, as POV-Ray's library path starts there; images go to OUT (default: a temporary
# folder, printed at the end): NAME-thrifty.png, NAME-povray.png and NAME-side.png (thrifty left, POV-Ray right,
# when oiiotool is installed). POV-Ray renders with the scene's own settings; a scene without `radiosity` in its
# text gets POV-Ray's default radiosity through an include header (+HI), so that both show indirect light.
# Without povray installed, only thrifty renders, and the script says so.
# Usage: tests/povray-compare.sh [--size WxH] [--out DIR] [--timeout S] [--thrifty PATH] FILE.pov...
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
size="160x120"; out=""; limit=600; thrifty="$here/build/thrifty"; files=()
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size="$2"; shift ;;
    --out) out="$2"; shift ;;
    --timeout) limit="$2"; shift ;;
    --thrifty) thrifty="$2"; shift ;;
    *) files+=("$1") ;;
  esac
  shift
done
[ ${#files[@]} -gt 0 ] || { echo "usage: $0 [--size WxH] [--out DIR] [--timeout S] [--thrifty PATH] FILE.pov..." >&2; exit 2; }
[ -n "$out" ] || out=$(mktemp -d)
mkdir -p "$out"; out=$(cd "$out" && pwd)
width=${size%x*}; height=${size#*x}
povray=$(command -v povray || true)
[ -n "$povray" ] || echo "povray is not installed (Debian: apt-get install povray povray-includes): thrifty only" >&2
side=$(command -v oiiotool || true)
seconds() { echo "$(date +%s.%N) - $1" | bc; }
echo "| file | thrifty loads | thrifty s | POV-Ray s |"
echo "|---|---|---|---|"
for f in "${files[@]}"; do
  f=$(cd "$(dirname "$f")" && pwd)/$(basename "$f")
  name=$(basename "$f" .pov)
  start=$(date +%s.%N)
  err=$(cd "$(dirname "$f")" && timeout "$limit" "$thrifty" render "$f" -o "$out/$name-thrifty.png" --quiet \
          --set image.width="$width" --set image.height="$height" 2>&1 >/dev/null); rc=$?
  t_thrifty=$(seconds "$start")
  first=$(printf '%s\n' "$err" | grep -m1 ': error: ' | sed -e 's/^[^ ]*: error: //' -e 's/|/\\|/g' | cut -c1-100)
  loaded="yes"
  [ $rc -eq 0 ] || loaded="no: ${first:-exit $rc}"
  [ $rc -eq 124 ] && loaded="timed out after ${limit} s"
  t_povray="-"
  if [ -n "$povray" ]; then
    header=()
    if ! grep -q 'radiosity *{' "$f"; then
      printf 'global_settings { radiosity { } }\n' > "$out/radiosity-header.inc"
      header=(+HI"$out/radiosity-header.inc")
    fi
    start=$(date +%s.%N)
    (cd "$(dirname "$f")" && timeout "$limit" "$povray" +I"$f" +O"$out/$name-povray.png" +FN +W"$width" +H"$height" \
       -D -P +L/usr/share/povray-3.7/include "${header[@]}" >"$out/$name-povray.log" 2>&1)
    prc=$?
    t_povray=$(seconds "$start")
    [ $prc -eq 0 ] || t_povray="failed (exit $prc, see $name-povray.log)"
  fi
  if [ -n "$side" ] && [ -f "$out/$name-thrifty.png" ] && [ -f "$out/$name-povray.png" ]; then
    oiiotool "$out/$name-thrifty.png" "$out/$name-povray.png" --mosaic:pad=4 2x1 -o "$out/$name-side.png" 2>/dev/null
  fi
  printf '| %s | %s | %.1f | %s |\n' "$name.pov" "$loaded" "$t_thrifty" \
    "$( [ "$t_povray" = "-" ] || [[ "$t_povray" == failed* ]] && echo "$t_povray" || printf '%.1f' "$t_povray")"
done
echo
echo "images in $out"
