#!/usr/bin/env bash
# The one way golden references change: re-renders every tests/golden/scenes/NAME.scene into
# references/NAME.exr and prints how far each new reference is from the old one. Review the printed figures and
# the images, then commit the references with a message that says why they changed.
#   tests/golden/update-golden.sh [path/to/thrifty] [NAME...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
thrifty=${1:-"$here/../../build/thrifty"}
shift || true
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for s in "$here"/scenes/*.scene; do names+=("$(basename "$s" .scene)"); done
fi
mkdir -p "$here/references"
for name in "${names[@]}"; do
  new="$here/references/.$name.new.exr"
  "$thrifty" render "$here/scenes/$name.scene" -o "$new" --quiet
  if [ -f "$here/references/$name.exr" ]; then
    echo "$name: $("$thrifty" compare "$here/references/$name.exr" "$new" 2>&1 | tr '\n' ' ')"
  else
    echo "$name: new reference"
  fi
  mv "$new" "$here/references/$name.exr"
  rm -f "$new.stats.json" "$here/references/.$name.new.stats.json"
done
