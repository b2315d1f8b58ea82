#!/usr/bin/env bash
# End-to-end: the default scene, shortened to N = 200, through `cohdem run` and `cohdem info`;
# a finished run is not redone; a bad scene stops with exit status 2 and writes nothing.
# usage: e2e_default_scene.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

sed -e 's/^N = 1400/N = 200/' "$src/scenes/default.toml" > short.toml
grep -q '^N = 200' short.toml || { echo "FAIL: could not shorten the default scene"; exit 1; }

"$cohdem" run short.toml --check > check.log
grep -q 'N = 200' check.log || { echo "FAIL: --check does not report the plan"; exit 1; }
[ ! -e out ] || { echo "FAIL: --check wrote files"; exit 1; }

"$cohdem" run short.toml > run.log 2> progress.log || { cat run.log progress.log; echo "FAIL: run"; exit 1; }
grep -q '^equilibrated' run.log || { cat run.log; echo "FAIL: not equilibrated"; exit 1; }
"$cohdem" info out/default.h5 > info.log
cat info.log
grep -Eq '^ +1 +P\*=0.01 .* yes +1 1 1 1$' info.log || { echo "FAIL: info does not list the equilibrium state"; exit 1; }

"$cohdem" run short.toml > again.log
grep -q 'already complete' again.log || { cat again.log; echo "FAIL: a finished run was redone"; exit 1; }

sed -e 's/^e_N = 0.015/e_N = 1.5/' -e 's|out/default.h5|out/bad.h5|' short.toml > bad.toml
set +e
"$cohdem" run bad.toml > bad.log 2>&1
status=$?
set -e
[ $status = 2 ] || { cat bad.log; echo "FAIL: bad scene exit status $status, expected 2"; exit 1; }
grep -q 'material.e_N' bad.log || { cat bad.log; echo "FAIL: the error does not name the key"; exit 1; }
[ ! -e out/bad.h5 ] || { echo "FAIL: a bad scene wrote output"; exit 1; }
echo "e2e: all checks passed"
