#!/usr/bin/env bash
# The convergence study of docs/ACCURACY.md, whole: every run (resumable: stop it at any time and
# start it again), then the table and the Pareto plot. Hours of one core; outputs under
# out/convergence/ (outside git).
# usage: scripts/accuracy_study.sh [BUILD/apps/cohdem]
set -euo pipefail
cd "$(dirname "$0")/.."
cohdem=${1:-build/apps/cohdem}
[ -x "$cohdem" ] || { echo "accuracy_study.sh: no cohdem at $cohdem (build it first)" >&2; exit 2; }
run() { scripts/convergence.py run --cohdem "$cohdem" "$@"; }

# The screen, N = 200, first compression state.
run --n 200 --seeds 1 2 3 4 5 --families type1,cohesionless \
    --settings old_default,pure,gated_5,gated_1,gated_20,gated_5_dashpots,gated_5_dt_0.05,gated_5_dt_0.025,gated_5_tolerance_0.1,gated_5_check_10,gated_5_cell_mass_0.1,gated_5_mc_1000
run --n 200 --seeds 1 --families type1,cohesionless --settings reference,no_local_damping,no_dashpots,cell_mass_0.1
run --n 200 --seeds 1 2 3 --families type2_R --settings old_default,gated_5,gated_20,gated_5_dt_0.05,gated_5_cell_mass_0.1,gated_5_tolerance_0.1
# The whole program with the shipped numerics, for the consolidation fit.
run --n 200 --seeds 1 2 3 4 5 --families type2_R --settings shipped --program full
# The trend at N = 1400.
run --n 1400 --seeds 1 --families type1,cohesionless --settings gated_5,old_default,pure

scripts/convergence.py report --json out/convergence/study.json
scripts/accuracy_report.py out/convergence/study.json --reference pure --reference-for type2_R=gated_20 \
    --plot docs/images/accuracy_pareto.png
"$cohdem" analyze --no-write out/convergence/N200_full/type2_R/shipped/type2_s*.h5 | grep -A3 'campaign of'
