#!/usr/bin/env bash
# Runs thrifty over a folder of POV-Ray scene files and prints a Markdown table: file, loads (or its first error),
# renders (with --render), seconds; then the counts. The files are read where they are; nothing is written into the
# source tree (renders go to a temporary folder).
# Usage: tests/povray-corpus.sh FOLDER [--render] [--size WxH] [--timeout S] [--thrifty PATH]
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
folder=""; render=0; size="80x60"; limit=60; thrifty="$here/build/thrifty"
while [ $# -gt 0 ]; do
  case "$1" in
    --render) render=1 ;;
    --size) size="$2"; shift ;;
    --timeout) limit="$2"; shift ;;
    --thrifty) thrifty="$2"; shift ;;
    *) folder="$1" ;;
  esac
  shift
done
[ -n "$folder" ] || { echo "usage: $0 FOLDER [--render] [--size WxH] [--timeout S] [--thrifty PATH]" >&2; exit 2; }
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
width=${size%x*}; height=${size#*x}
files=0; loads=0; renders=0
echo "| file | loads | renders | seconds |"
echo "|---|---|---|---|"
while IFS= read -r -d '' f; do
  files=$((files + 1))
  rel=${f#"$folder"/}
  start=$(date +%s.%N)
  # The scene's own folder first, as POV-Ray's library path does with its current folder.
  err=$(cd "$(dirname "$f")" && timeout "$limit" "$thrifty" check "$f" 2>&1 >/dev/null); rc=$?
  first=$(printf '%s\n' "$err" | grep -m1 ': error: ' | sed -e 's/^[^ ]*: error: //' -e 's/|/\\|/g' | cut -c1-110)
  [ $rc -eq 124 ] && first="timed out after ${limit} s"
  loaded="no: ${first:-exit $rc}"; rendered="-"
  if [ $rc -eq 0 ]; then
    loaded="yes"; loads=$((loads + 1))
    if [ $render -eq 1 ]; then
      (cd "$(dirname "$f")" && timeout "$limit" "$thrifty" render "$f" -o "$out/image.png" --quiet \
        --set image.width="$width" --set image.height="$height" >/dev/null 2>&1); rrc=$?
      if [ $rrc -eq 0 ]; then rendered="yes"; renders=$((renders + 1)); elif [ $rrc -eq 124 ]; then rendered="timed out"
      else rendered="no (exit $rrc)"; fi
    fi
  fi
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  printf '| %s | %s | %s | %.1f |\n' "$rel" "$loaded" "$rendered" "$seconds"
done < <(find "$folder" -name '*.pov' -print0 | sort -z)
echo
echo "files: $files, load: $loads, render: $renders"
