#!/usr/bin/env bash
# The yield-surface figure of docs/ from one command: runs a probe scene (its samples in worker
# processes; resumed where it stopped), analyses its run files (the failure points and the
# modified Cam-clay fits, printed and kept in OUT/analyze.txt), plots them, and copies the figure
# to docs/images/yield_surface.png.
# usage: scripts/yield_probe.sh [SCENE [OUT]]   (default scenes/yield_probe.toml, out/yield_probe)
#   COHDEM=path  the program (default build/apps/cohdem)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scene=${1:-$root/scenes/yield_probe.toml}
out=${2:-out/yield_probe}
cohdem=${COHDEM:-$root/build/apps/cohdem}
"$cohdem" run "$scene" -o "$out"
runs=("$out"/*_s[0-9]*.h5)  # the samples, not the campaign summary
"$cohdem" analyze "${runs[@]}" --bootstrap 0 | tee "$out/analyze.txt"
"$cohdem" plot "${runs[@]}" -o "$out/plots"
cp "$out/plots/yield_surface.png" "$root/docs/images/yield_surface.png"
echo "wrote $root/docs/images/yield_surface.png"
