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
# A weaker damping behind the gate; a light cell with a damping of its own (these do not settle:
# 1000 T0 each).
run --n 200 --seeds 1 2 3 4 5 --families type1,cohesionless --settings gated_5_ld_0.1,gated_5_ld_0.03
run --n 200 --seeds 1 --families type1,cohesionless --settings gated_5_cell_mass_0.01_damped,gated_5_cell_mass_0.001_damped
# Along the program, N = 200: the settings that move the trajectory, against the longest settle time.
run --n 200 --seeds 1 2 3 --families type2_R --settings gated_20,old_default,gated_5_dt_0.05,gated_5_tolerance_0.1 --program full
# The trend at N = 1400, then the shipped numerics against the undamped dynamics (the settle time of
# 20 T0 for type 2) on 3 seeds of every family, and the two single knobs at the edge of significance.
run --n 1400 --seeds 1 --families type1,cohesionless --settings gated_5,old_default,pure
run --n 1400 --seeds 1 2 3 --families type1,cohesionless,cohesionless_R --settings gated_5,pure
# No undamped reference for these: their undamped relaxations ring for thousands of T0.
run --n 1400 --seeds 1 2 3 --families type1_R,type2,type2_R --settings gated_5,gated_20
run --n 1400 --seeds 1 2 3 --families cohesionless --settings gated_5_cell_mass_0.1,gated_5_dt_0.05
# The default protocol whole on 5 seeds, for the consolidation fit.
run --n 1400 --seeds 1 2 3 4 5 --families type2_R --settings shipped --program full
run --n 1400 --seeds 1 2 3 --families type2_R --settings gated_20 --program full
run --n 1400 --seeds 1 2 --families type2_R --settings gated_50 --program full
# Type 1 and cohesionless along the program, against the undamped dynamics.
run --n 200 --seeds 1 2 3 --families cohesionless,type1 --settings gated_5,pure --program full

# The consolidation fit of every whole program, stored in its run file for the report.
for f in out/convergence/N*_full/*/*/*_s*.h5; do "$cohdem" analyze "$f" > /dev/null; done

scripts/convergence.py report --json out/convergence/study.json
scripts/accuracy_report.py out/convergence/study.json --reference pure --reference-for type2_R=gated_20 --reference-for type2=gated_20 --reference-for type1_R=gated_20 \
    --plot docs/images/accuracy_pareto.png
# The joint fits: 5 seeds of the shipped numerics, and 3 seeds per setting along the program.
for study in N200_full N1400_full; do
    "$cohdem" analyze --no-write out/convergence/$study/type2_R/shipped/type2_s*.h5 | grep -A3 'campaign of'
    for d in out/convergence/$study/type2_R/*/; do
        echo "$study $(basename "$d"), seeds 1 to 3:"
        "$cohdem" analyze --no-write "$d"type2_s[123].h5 | grep 'joint fit'
    done
done
