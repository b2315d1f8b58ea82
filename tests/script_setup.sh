# Sourced by the end-to-end test scripts: a scratch folder removed on exit (with any process the
# script left running), the Python that has h5py, and the short scene several of them run.
work=$(mktemp -d)
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
cd "$work"
py=/usr/bin/python3
[ -x "$py" ] || py=python3

# short_program_scene DIR N SAMPLES STEPS_PER_DECADE: the default material, type 1 samples of N
# disks compressed from P* = 0.1 to 0.3, nothing computed beside the states; output into DIR.
short_program_scene() {
  cat <<TOML
[sample]
type = "type1"
N = $2
samples = $3
[program]
P_star = 0.1
P_star_max = 0.3
steps_per_decade = $4
decompress = false
moduli = false
[analysis]
at_end = false
[output]
directory = "$1"
TOML
}
