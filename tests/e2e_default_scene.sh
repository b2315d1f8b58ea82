#!/usr/bin/env bash
# End-to-end: the default scene, shortened (N = 150, P* from 0.01 to 0.0316 and back), through
# `cohdem run` and `cohdem info`, audited by scripts/audit_run.py; a finished run is not redone;
# a run killed with SIGKILL resumes and ends with the same states as the uninterrupted one; a bad
# scene stops with exit status 2 and writes nothing.
# usage: e2e_default_scene.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$1
src=$2
work=$(mktemp -d)
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
cd "$work"

sed -e 's/^N = 1400/N = 150/' -e 's/^P_star_max = 13.33 /P_star_max = 0.0316/' -e 's/^steps_per_decade = 8 /steps_per_decade = 2/' \
    -e 's/^mc_sweeps = 200 /mc_sweeps = 20/' -e 's/^progress_seconds = 5.0 /progress_seconds = 0.5/' \
    "$src/scenes/default.toml" > short.toml
grep -q '^N = 150' short.toml && grep -q '^P_star_max = 0.0316' short.toml && grep -q '^steps_per_decade = 2' short.toml &&
  grep -q '^progress_seconds = 0.5' short.toml ||
  { echo "FAIL: could not shorten the default scene"; exit 1; }
# Debian's python3 carries python3-h5py (scripts/setup.sh); another python3 on PATH may not.
py=/usr/bin/python3
[ -x "$py" ] || py=python3
states() { "$cohdem" info "$1" 2>/dev/null | head -1 | awk '{print $2}'; }

"$cohdem" run short.toml --check > check.log
grep -q 'N = 150' check.log || { echo "FAIL: --check does not report the plan"; exit 1; }
[ ! -e out ] || { echo "FAIL: --check wrote files"; exit 1; }

"$cohdem" run short.toml > run.log 2> progress.log || { cat run.log progress.log; echo "FAIL: run"; exit 1; }
cat run.log
file=out/default/type2_s1.h5
grep -q "$file: complete, 6 states" run.log || { echo "FAIL: not complete"; exit 1; }
grep -q '^\[run\] sample 1/1 type2_s1 | state ' progress.log || { echo "FAIL: no progress lines"; exit 1; }
"$cohdem" info $file > info.log
cat info.log
grep -Eq '^ +3 compression P\*=0.01 .* yes +1 1 1 1 +[0-9.e+-]+ +[0-9.e+-]+$' info.log ||
  { echo "FAIL: info does not list the state at P*=0.01 with its dashpot share"; exit 1; }
# Every stored force, balance and stress recomputed from the raw arrays by independent code.
"$py" "$src/scripts/audit_run.py" $file || { echo "FAIL: the audit of the run file"; exit 1; }
grep -q '^type2,5,decompression,0.01,1,1,' out/default/campaign.csv || { cat out/default/campaign.csv; echo "FAIL: campaign summary"; exit 1; }
# [analysis] at_end: the analysis stored in the run file and the plots beside it.
for png in phi_vs_pressure coordination force_distribution scattering_function moduli; do
  [ -s out/default/type2_s1_plots/$png.png ] || { ls out/default/type2_s1_plots; echo "FAIL: no plot $png"; exit 1; }
done
"$py" -c "
import h5py, sys
s = h5py.File(sys.argv[1])['states']
a = [k for k in s if 'analysis' in s[k]]
assert len(a) == 4, a  # P*=0 and the three program states
assert abs(s[a[1]]['analysis'].attrs['phi_mesh'] - s[a[1]]['analysis'].attrs['phi']) < 5e-3
" $file || { echo "FAIL: analysis in the run file"; exit 1; }
"$cohdem" analyze --no-write $file > analyze.log || { cat analyze.log; echo "FAIL: analyze"; exit 1; }
grep -q "too few compression states" analyze.log || { cat analyze.log; echo "FAIL: the short run cannot be fitted"; exit 1; }

"$cohdem" run short.toml > again.log
grep -q 'already complete' again.log || { cat again.log; echo "FAIL: a finished run was redone"; exit 1; }

# Killed (SIGKILL) once the third state is saved, then resumed: the same states, bit for bit.
mkdir killed && sed -e 's|directory = "out/default"|directory = "out/killed"|' short.toml > killed/short.toml
cd killed
"$cohdem" run short.toml > run1.log 2>&1 &
pid=$!
for _ in $(seq 1 1200); do
  n=$(states out/killed/type2_s1.h5 || true)
  [ "${n:-0}" -ge 3 ] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.1
done
kill -9 $pid 2>/dev/null || { echo "FAIL: the run ended before it could be killed"; exit 1; }
wait $pid 2>/dev/null || true
n=$(states out/killed/type2_s1.h5)
[ "$n" -lt 6 ] || { echo "FAIL: killed too late ($n states)"; exit 1; }
"$cohdem" run short.toml > run2.log 2>&1 || { cat run2.log; echo "FAIL: resumed run"; exit 1; }
grep -q "resumed from state $((n - 1))" run2.log || { cat run2.log; echo "FAIL: did not resume from state $((n - 1))"; exit 1; }
"$py" "$src/tests/compare_run_files.py" ../$file out/killed/type2_s1.h5 || { echo "FAIL: resumed run differs"; exit 1; }
cd ..

# Moduli of every equilibrium state, written into the run file; a bad index names the range.
before=$(md5sum < $file)
"$cohdem" moduli --state 3 --no-write $file > moduli_dry.log 2>&1 || { cat moduli_dry.log; echo "FAIL: moduli --no-write"; exit 1; }
[ "$(md5sum < $file)" = "$before" ] || { echo "FAIL: --no-write changed the file"; exit 1; }
set +e
"$cohdem" moduli $file > moduli.log 2>&1
status=$?
set -e
[ $status = 0 ] || [ $status = 3 ] || { cat moduli.log; echo "FAIL: moduli exit status $status"; exit 1; }
grep -q "skipped: not an equilibrium state" moduli.log || { cat moduli.log; echo "FAIL: the fluid was not skipped"; exit 1; }
"$py" - $file <<'PY' || { cat moduli.log; echo "FAIL: moduli in the run file"; exit 1; }
import h5py, sys
f = h5py.File(sys.argv[1])
states = f["states"]
written = [k for k in states if "moduli" in states[k]]
assert len(written) >= len(states) - 2, written  # all but the fluid and the aggregate
for k in written:
    m = states[k]["moduli"].attrs
    if m["stable"]:
        assert m["B_reuss"] <= m["B_voigt"] and m["B"] > 0 and m["G"] > 0, (k, dict(m))
print("moduli of", len(written), "states, B at the last:", states[written[-1]]["moduli"].attrs["B"])
PY
set +e
"$cohdem" moduli --state 999 $file > moduli_bad.log 2>&1
status=$?
set -e
[ $status = 2 ] && grep -q "out of range" moduli_bad.log || { cat moduli_bad.log; echo "FAIL: bad state index"; exit 1; }
# A picture of the last state, and a bad size refused with exit status 2 and the option named.
"$cohdem" render $file --width 400 -o last.png > render.log 2>&1 && [ -s last.png ] || { cat render.log; echo "FAIL: render"; exit 1; }
set +e
"$cohdem" render $file --width 0 -o zero.png > render_bad.log 2>&1
status=$?
set -e
[ $status = 2 ] && grep -q -- "--width" render_bad.log && [ ! -e zero.png ] || { cat render_bad.log; echo "FAIL: bad size"; exit 1; }

sed -e 's/^e_N = 0.015/e_N = 1.5/' -e 's|out/default|out/bad|' short.toml > bad.toml
set +e
"$cohdem" run bad.toml > bad.log 2>&1
status=$?
set -e
[ $status = 2 ] || { cat bad.log; echo "FAIL: bad scene exit status $status, expected 2"; exit 1; }
grep -q 'material.e_N' bad.log || { cat bad.log; echo "FAIL: the error does not name the key"; exit 1; }
[ ! -e out/bad ] || { echo "FAIL: a bad scene wrote output"; exit 1; }
echo "e2e: all checks passed"
