#!/usr/bin/env bash
# Stability at the extremes: small scenes at the edges of the parameters, each run by
# `cohdem run` under a timeout, and one table row per cell: the outcome, the exit status, the
# wall time, the states saved, the criteria of the last one, whether every number in the output
# files is finite, and the first line of the message.
#
# A cell passes when it equilibrated or reported its budget missed with finite states, or
# stopped at once with a message (exit 2: bad input, naming the key; 4: numerical failure, the
# run file left as it was), and its exit status is one its row allows.
# It fails on a crash (a signal), a hang (its timeout), another exit status, or a NaN or
# infinity written to a file.
#
# usage: scripts/extremes.sh COHDEM [--fast]
#   --fast  a few cells with short budgets (the ctest label `extremes`), well under a minute
# Runs with OMP_NUM_THREADS=1 unless it is set. Exit status 0 when every cell passes, else 1.
set -euo pipefail
[ $# -ge 1 ] && [ -x "$1" ] || { echo "usage: scripts/extremes.sh BUILD/apps/cohdem [--fast]" >&2; exit 2; }
cohdem=$(realpath "$1")
fast=0
[ "${2:-}" = --fast ] && fast=1
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} OMP_PROC_BIND=${OMP_PROC_BIND:-false}
# Debian's python3 carries python3-h5py (scripts/setup.sh); another python3 on PATH may not.
py=/usr/bin/python3
[ -x "$py" ] || py=python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# The base of every cell: type 1, N = 100, P* = 0.1, with the shipped scenes' numerics, so that
# it equilibrates within its budget (about 33 T0); a cell changes a few keys of it.
max_time=50
[ $fast = 1 ] && max_time=5
base=(sample.type='"type1"' sample.N=100 sample.mc_sweeps=20 program.P_star=0.1 program.max_time=$max_time
      numerics.dt_fraction=0.1 numerics.local_damping=0.3 output.progress_seconds=1e9)

# scene FILE KEY=VALUE ...: the base with these keys set (TOML values, later ones win).
scene() {
  local file=$1
  shift
  "$py" - "$file" "${base[@]}" "$@" <<'EOF'
import sys
tables = {}
for item in sys.argv[2:]:
    key, value = item.split("=", 1)
    table, name = key.split(".")
    tables.setdefault(table, {})[name] = value
with open(sys.argv[1], "w") as f:
    f.write("# stability at the extremes: one cell of scripts/extremes.sh\n")
    for table, keys in tables.items():
        f.write(f"[{table}]\n" + "".join(f"{k} = {v}\n" for k, v in keys.items()))
EOF
}

# report DIR: "STATES CRITERIA FINITE" of the run files in DIR. CRITERIA: F M S K for the
# force, moment, stress and kinetic criteria of the last state, '.' for one that did not hold.
report() {
  "$py" - "$1" <<'EOF'
import glob, sys
import h5py, numpy as np
files = sorted(glob.glob(sys.argv[1] + "/*.h5"))
bad = []
def check(name, obj):
    for key, value in obj.attrs.items():
        a = np.asarray(value)
        if a.dtype.kind in "fc" and not np.all(np.isfinite(a)):
            bad.append(f"{name}@{key}")
    if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "fc" and not np.all(np.isfinite(obj[()])):
        bad.append(name)
states, criteria = 0, "-"
for path in files:
    with h5py.File(path, "r") as f:
        check("/", f)
        f.visititems(check)
        if "states" in f:
            names = sorted(f["states"])
            states += len(names)
            last = f["states"][names[-1]] if names else None
            # The fluid and the type-2 aggregation have goals of their own, not the criteria.
            if last is not None and last.attrs["label"] not in ("hard-disk fluid", "aggregated"):
                criteria = "".join(c if h else "." for c, h in zip("FMSK", last.attrs["criteria"]))
finite = "-" if not files else ("yes" if not bad else "NO:" + bad[0])
print(states, criteria, finite)
EOF
}

# damage DIR MODE: the run file keeps its first state only (the fluid), whose disks are moved:
# `overlap` puts every odd disk onto its predecessor, overlapping by half the sum of the radii;
# `coincident` puts disk 1 on disk 0's centre. A resumed run starts from that state.
damage() {
  "$py" - "$1" "$2" "$(dirname "${BASH_SOURCE[0]}")" <<'EOF'
import glob, sys
import h5py, numpy as np
sys.path.insert(0, sys.argv[3])
import rebind_run
path = glob.glob(sys.argv[1] + "/type*_s*.h5")[0]
with h5py.File(path, "r+") as f:
    for name in sorted(f["states"])[1:]:
        del f["states"][name]
    p = f["states/00000/particles"]
    L = f["states/00000"].attrs["cell_length"]
    sx, sy, d = p["sx"][()], p["sy"][()], p["diameter"][()]
    pairs = range(1, len(sx), 2) if sys.argv[2] == "overlap" else [1]
    for k in pairs:
        gap = 0.5 * (d[k] + d[k - 1]) * (0.5 if sys.argv[2] == "overlap" else 0.0)
        sx[k] = (sx[k - 1] + gap / L[0]) % 1.0
        sy[k] = sy[k - 1]
    p["sx"][...] = sx
    p["sy"][...] = sy
    del p  # the state file closes with its last open object: before it is sealed below
# An edit made on purpose: bound to the run again (its checksums and seals), as cohdem never would.
rebind_run.main(path)
EOF
}

failures=0
rows=()
# cell NAME TIMEOUT ALLOWED_EXITS [--damage MODE] KEY=VALUE ...
cell() {
  local name=$1 limit=$2 allowed=$3
  shift 3
  local mode=""
  if [ "${1:-}" = --damage ]; then
    mode=$2
    shift 2
  fi
  mkdir "$name"
  scene "$name/scene.toml" output.directory="\"$name/out\"" "$@"
  if [ -n "$mode" ]; then
    timeout -k 5 "$limit" "$cohdem" run "$name/scene.toml" > "$name/first.log" 2>&1 || true
    damage "$name/out" "$mode"
  fi
  local before
  before=$(cat "$name"/out/*_s*.h5 2>/dev/null | md5sum || true)
  local start=$SECONDS rc=0
  timeout -k 5 "$limit" "$cohdem" run "$name/scene.toml" > "$name/stdout.log" 2> "$name/stderr.log" || rc=$?
  local wall=$((SECONDS - start)) outcome message pass=1
  case $rc in
    0) outcome="equilibrated"; message=$(grep -m1 'complete' "$name/stdout.log" || true) ;;
    3) outcome="budget reported"; message=$(grep -m1 '^cohdem:' "$name/stderr.log" || true) ;;
    2) outcome="refused (bad input)"; message=$(grep -m1 '^cohdem:' "$name/stderr.log" || true) ;;
    4) outcome="stopped: numerical failure"; message=$(grep -m1 '^cohdem:' "$name/stderr.log" || true) ;;
    124 | 137) outcome="HUNG (timeout ${limit} s)"; pass=0 ;;
    *) if [ $rc -gt 128 ]; then outcome="CRASHED (signal $((rc - 128)))"; pass=0
       else outcome="stopped: error"; message=$(grep -m1 '^cohdem:' "$name/stderr.log" || true); fi ;;
  esac
  [ -n "${message:-}" ] || message=$(grep -v '^\[run\]' "$name/stderr.log" | head -1 || true)
  read -r states criteria finite < <(report "$name/out" 2>/dev/null || echo "? ? NO:unreadable")
  [[ "$finite" == NO* ]] && pass=0
  # A numerical failure leaves the run file as it was (the cells that start from one).
  [ $rc = 4 ] && [ "$(cat "$name"/out/*_s*.h5 2>/dev/null | md5sum)" != "$before" ] && pass=0
  [[ "|$allowed|" == *"|$rc|"* ]] || pass=0
  [ $pass = 1 ] || failures=$((failures + 1))
  local verdict=ok
  [ $pass = 1 ] || verdict=FAIL
  message=${message#cohdem: }
  [ ${#message} -le 260 ] || message="${message:0:257}..."
  rows+=("$(printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s |' "$name" "$outcome" "$rc" "$wall" "$states" \
           "$criteria" "$finite" "$verdict" "$message")")
  echo "${rows[-1]}" >&2
}

# The stability estimate of the base material (cohdem run --check prints it).
scene estimate.toml output.directory='"estimate"'
estimate=$("$cohdem" run estimate.toml --check | sed -n 's/.*stability estimate \([0-9.e+-]*\)).*/\1/p')
dt_09=$("$py" -c "print(f'{0.9 * $estimate:.4g}')")

if [ $fast = 1 ]; then
  cell base 60 "0|3"
  cell e_N_1 60 "0|3" material.e_N=1
  cell N_2 30 "2" sample.N=2
  cell dt_0.9x_estimate 60 "0|3" numerics.dt_fraction=$dt_09
  cell phi_0.5_N_2000 60 "2" sample.phi=0.5 sample.N=2000
  cell coincident_disks 60 "4" --damage coincident
else
  cell base 120 "0|3"
  cell kappa_1e3 120 "0|3" material.K_N=1e3
  cell kappa_1e7 300 "0|3" material.K_N=1e7 program.max_time=5
  cell e_N_1e-3 120 "0|3" material.e_N=1e-3
  cell e_N_0.99 120 "0|3" material.e_N=0.99
  cell e_N_1 120 "0|3" material.e_N=1
  cell mu_0 120 "0|3" material.mu=0
  cell mu_10 120 "0|3" material.mu=10
  cell mu_R_0.5_K_R_1e-2 120 "0|3" material.mu_R=0.5 material.K_R=1e3
  cell D0_1e-6 120 "0|3" material.D0=1e-6
  cell D0_0.1 120 "0|3" material.D0=0.1
  cell P_star_1e-3 120 "0|3" program.P_star=1e-3
  cell P_star_1e3 120 "0|3" program.P_star=1e3
  cell dt_0.9x_estimate 120 "0|3" numerics.dt_fraction=$dt_09
  cell d_min_0.1 300 "0|3" grains.d_min=0.1 program.max_time=5
  cell N_2 30 "2" sample.N=2
  cell N_3 30 "2" sample.N=3
  cell N_10_smallest_allowed 120 "0|3" sample.N=10
  cell N_10_P_equal_K_N 120 "2" sample.N=10 material.K_N=1e3 program.P_star=1e3 program.max_time=100
  cell N_1e5 300 "0|3" sample.N=100000 sample.mc_sweeps=200 program.max_time=0.1
  cell phi_0.05 120 "0|3" sample.phi=0.05
  cell phi_0.5 120 "0|3|2" sample.phi=0.5
  cell phi_0.5_N_2000 120 "2" sample.phi=0.5 sample.N=2000
  cell type2_D0_1e-6 120 "0|3" sample.type='"type2"' sample.aggregation_time=20 material.D0=1e-6
  cell overlapping_input 120 "0|3" --damage overlap
  cell coincident_disks 60 "4" --damage coincident
fi

echo
echo "cohdem run, OMP_NUM_THREADS=$OMP_NUM_THREADS; base: ${base[*]}"
echo "criteria of the last state: F force, M moment, S stress, K kinetic; '.': did not hold"
echo
echo "| cell | outcome | exit | wall s | states | criteria | finite | verdict | message (first line) |"
echo "|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo
if [ $failures -gt 0 ]; then
  echo "extremes: $failures cell(s) FAILED"
  exit 1
fi
echo "extremes: all ${#rows[@]} cells passed"
