#!/usr/bin/env bash
# The installed program needs neither the source tree nor the build tree: `cmake --install` into
# a scratch prefix, the prefix then moved, and from a folder outside every tree the program runs
# a short scene that asks for the analysis and the plots at its end, then `cohdem plot` on its
# run file; both draw their PNG files with the plot script installed beside the program.
# usage: install_tree.sh CMAKE BUILD_DIR SOURCE_DIR
set -euo pipefail
cmake=$1
build=$2
src=$3
source "$src/tests/script_setup.sh"
fail() {
  cat "$work"/*.log 2> /dev/null || true
  echo "FAIL: $*"
  exit 1
}
"$cmake" --install "$build" --prefix "$work/prefix" > install.log || fail "cmake --install"
[ -x prefix/bin/cohdem ] || fail "no bin/cohdem in the prefix"
[ -f prefix/share/cohdem/plot_run.py ] || fail "no share/cohdem/plot_run.py in the prefix"
! grep -qF "$src/scripts" prefix/bin/cohdem || fail "the installed program names the source tree's scripts"
mv prefix moved  # found relative to the program, not where it was installed
cohdem=$work/moved/bin/cohdem
mkdir elsewhere
cd elsewhere
short_program_scene out 40 1 4 | sed 's/^at_end = false/at_end = true/' > scene.toml
"$cohdem" --threads 1 run scene.toml > ../run.log 2>&1 || fail "the installed program's run"
for png in phi_vs_pressure coordination force_distribution scattering_function; do
  [ -s out/type1_s1_plots/$png.png ] || fail "the run drew no $png.png"
done
"$cohdem" plot out/type1_s1.h5 -o plots > ../plot.log 2>&1 || fail "the installed program's plot"
for png in phi_vs_pressure coordination force_distribution scattering_function; do
  [ -s plots/$png.png ] || fail "cohdem plot drew no $png.png"
done
echo "installed, moved, and run from $PWD: the run's plots and cohdem plot's, by the installed script"
