#!/usr/bin/env bash
# Every shipped scene parses, validates and reports its plan (`cohdem run --check`), writing
# nothing, states its numerical aids with their measured deviation, and opens with a comment
# line on what it reproduces.
# usage: scenes_validate.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
count=0
for scene in "$src"/scenes/*.toml; do
  head -1 "$scene" | grep -q '^# ' || { echo "FAIL: $scene does not open with a comment line"; exit 1; }
  "$cohdem" run "$scene" --check > check.log 2>&1 || { cat check.log; echo "FAIL: $scene does not validate"; exit 1; }
  grep -q ' states: ' check.log || { cat check.log; echo "FAIL: $scene: no plan reported"; exit 1; }
  # The shipped numerics, with their measured deviation (docs/ACCURACY.md), stated before a run.
  grep -q 'aids: local damping 0.3 once the contacts have held for 5 T0; measured' check.log ||
    { cat check.log; echo "FAIL: $scene: the aids line does not state the shipped gate and its measured deviation"; exit 1; }
  count=$((count + 1))
done
[ -z "$(ls -A)" ] || [ "$(ls -A)" = check.log ] || { ls -A; echo "FAIL: --check wrote files"; exit 1; }
[ $count -ge 8 ] || { echo "FAIL: only $count scenes"; exit 1; }
echo "scenes: all $count validate"
