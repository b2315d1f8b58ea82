#!/usr/bin/env bash
# The h5py example of docs/FILE_FORMAT.md, run as written on a fresh run file (N = 40): it reads
# the last state through its link and the whole time series, which must hold as many rows as
# `cohdem info` counts.
# usage: file_format_example.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$1
src=$2
source "$src/tests/script_setup.sh"
short_program_scene out 40 1 4 > scene.toml
"$cohdem" --threads 1 run scene.toml > run.log
sed -n '/^```python/,/^```$/p' "$src/docs/FILE_FORMAT.md" | sed '1d;$d' > example.py
[ -s example.py ] || { echo "FAIL: no Python example in docs/FILE_FORMAT.md"; exit 1; }
cat example.py - > checked.py <<'PY'
print("rows", len(t), len(z))
PY
"$py" checked.py > example.log || { cat example.log; echo "FAIL: the example does not run"; exit 1; }
cat example.log
grep -q "^compression P\*=" example.log || { echo "FAIL: the example did not read the last state"; exit 1; }
rows=$("$cohdem" info out/type1_s1.h5 | sed -n 's/.* \([0-9]*\) time-series rows.*/\1/p')
grep -q "^rows $rows $rows$" example.log || { echo "FAIL: the example's time series is not the $rows rows of info"; exit 1; }
echo "the example of docs/FILE_FORMAT.md reads the last state and the $rows rows of the time series"
