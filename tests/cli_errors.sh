#!/usr/bin/env bash
# Bad command lines of every subcommand are refused with exit status 2 and a message that names
# the option (or the positional argument) at fault, never with an abort; good ones still work.
# Nothing here runs a simulation: each bad value is refused before any work starts.
# usage: cli_errors.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
# Existing files for the positional arguments: the command line is checked before they are read.
touch run.h5 not_a_folder
scene=$src/scenes/default.toml
failures=0

refused() {  # NAME ARGS...: exit status 2, a `cohdem` message that contains NAME
  local name=$1 rc=0
  shift
  "$cohdem" "$@" > out.log 2> err.log || rc=$?
  if [ $rc != 2 ] || ! grep -q -- "$name" err.log || ! grep -q '^cohdem' err.log; then
    echo "FAIL: cohdem $* exited $rc (expected 2, a 'cohdem' message naming $name):"
    cat err.log
    failures=$((failures + 1))
  fi
}

# Global options and the subcommand itself.
refused --threads --threads 0 info run.h5
refused --threads --threads x info run.h5
refused --threads --threads 100000 bench
refused --threads --threads -1 info run.h5
refused frobnicate frobnicate
refused --no-such-option bench --no-such-option
refused "subcommand is required"
# run
refused scene run missing.toml
refused --output run "$scene" -o not_a_folder --check
# Output paths a run could not write into are refused by --check already.
refused "is a file, not a folder" run "$scene" -o run.h5/sub --check
refused "too long" run "$scene" -o "$(printf 'x%.0s' $(seq 1 300))" --check
sed 's#^directory = .*#directory = "run.h5"#' "$scene" > file_as_output.toml
refused "output.directory = 'run.h5': '.*run.h5' is a file" run file_as_output.toml --check
refused --jobs run "$scene" --jobs 0 --check
refused --batch run "$scene" --batch 0 --check
refused --batch run "$scene" --batch x --check
refused --output run "$scene" -o "" --check
mkdir -p a_folder
refused "scene: File is actually a directory" run a_folder
refused "choose one" run "$scene" --batch 2 --jobs 2 --check
# info
refused file info missing.h5
refused run.h5 info run.h5  # exists, but is no run file: the message names it
# render
refused --width render run.h5 -o x.png --width -3
refused --width render run.h5 -o x.png --width 1.5
refused --samples render run.h5 -o x.png --samples 0
refused --kind render run.h5 -o x.png --kind contours
refused --force-scale render run.h5 -o x.png --force-scale nan
refused --max-width render run.h5 -o x.png --max-width 0
refused --magnification render run.h5 -o x.png --magnification -1
refused --state render run.h5 -o x.png --state -1
refused --all render run.h5 -o x.png --all --state 2
refused --output render run.h5
refused --output render run.h5 -o missing_folder/x.png
# analyze
refused --bootstrap analyze --bootstrap -1 run.h5
refused --mesh-per-a analyze run.h5 --mesh-per-a inf
refused --supersampling analyze run.h5 --supersampling 0
refused --bins analyze run.h5 --bins x
refused files analyze missing.h5
# plot
refused --output plot run.h5 -o not_a_folder
refused files plot missing.h5 -o plots
# moduli
refused --state moduli run.h5 --state x
refused --pivot-tolerance moduli run.h5 --pivot-tolerance 2
refused --pivot-tolerance moduli run.h5 --pivot-tolerance nan
# bench: every list item checked on its own
refused --moduli-sizes bench --moduli --moduli-sizes 1400,x
refused --moduli-sizes bench --moduli --moduli-sizes 1234
refused --moduli-sizes bench --moduli-sizes 1400
refused --render-sizes bench --render --render-sizes 10976,-1
refused --render-width bench --render --render-width 8
refused --render bench --moduli --render
refused --sizes bench --sizes 0
refused --sizes bench --sizes 1400,x
refused --sizes bench --sizes 1234
# An empty item is refused, not dropped (CLI11's own list splitting would run 1400 and 5600).
refused "empty item" bench --sizes 1400,,5600
refused --states bench --states A,
refused --thread-counts bench --thread-counts ,1
refused --states bench --states A,C
refused --thread-counts bench --thread-counts 1,0
refused --steps bench --steps 0
refused --batch bench --batch 1,0
refused --batch bench --batch 2000
refused --repeats bench --repeats 101
refused --local-damping bench --local-damping 1
refused --local-damping bench --local-damping nan
refused --data bench --data /nonexistent
# An error that escapes a subcommand (here the internal child mode, without its peer state) is
# reported under the subcommand's name, not by an abort.
refused "cohdem: bench: cannot read LAMMPS data file" --threads 1 bench --child --child-n 1234 --child-state A

# Good command lines still work.
"$cohdem" --help > help.log || { echo "FAIL: --help"; failures=$((failures + 1)); }
grep -q bench help.log || { echo "FAIL: --help lists no subcommand"; failures=$((failures + 1)); }
"$cohdem" --threads 1 run "$scene" --check > check.log 2>&1 || { cat check.log; echo "FAIL: run --check"; failures=$((failures + 1)); }
grep -q ' states: ' check.log || { cat check.log; echo "FAIL: run --check printed no plan"; failures=$((failures + 1)); }
"$cohdem" --threads 1 bench --sizes 1400 --states A --thread-counts 1 --steps 10 > bench.log 2>&1 ||
  { cat bench.log; echo "FAIL: bench"; failures=$((failures + 1)); }
[ "$(awk '$3 == 1400 && $7 > 0' bench.log | wc -l)" = 1 ] || { cat bench.log; echo "FAIL: bench measured no row"; failures=$((failures + 1)); }

[ $failures = 0 ] || { echo "cli errors: $failures failure(s)"; exit 1; }
echo "cli errors: ok"
