#!/usr/bin/env bash
# The same short scene run by a GPU build and by a CPU build: the same states to rounding (the
# same contacts, Phi to 1e-10 relative; tests/compare_backends.py prints how far trajectories
# part). It runs in a CUDA build configured with COHDEM_CPU_REFERENCE (the cohdem of a CPU build)
# on a machine with a GPU (scripts/gpu_check.sh does both); elsewhere it is skipped with a message
# (exit 77).
# usage: backends_agree.sh COHDEM SOURCE_DIR BACKEND CPU_REFERENCE
set -euo pipefail
cohdem=$1
src=$2
backend=$3
reference=${4:-}
if [ "$backend" != cuda ]; then
  echo "SKIPPED: this build runs on CPU cores; the comparison runs in a CUDA build (scripts/gpu_check.sh)"
  exit 77
fi
if ! command -v nvidia-smi > /dev/null || ! nvidia-smi -L 2> /dev/null | grep -q GPU; then
  echo "SKIPPED: no GPU on this machine"
  exit 77
fi
if [ -z "$reference" ] || [ ! -x "$reference" ]; then
  echo "SKIPPED: no CPU build to compare with (configure with -DCOHDEM_CPU_REFERENCE=PATH/cohdem)"
  exit 77
fi
source "$src/tests/script_setup.sh"
scene() { short_program_scene "$1" 300 1 4; }  # scene OUTPUT_DIRECTORY
scene gpu > gpu.toml
scene cpu > cpu.toml
"$cohdem" run gpu.toml > gpu.log 2>&1 || { cat gpu.log; echo "FAIL: the GPU run"; exit 1; }
"$reference" --threads 2 run cpu.toml > cpu.log 2>&1 || { cat cpu.log; echo "FAIL: the CPU run"; exit 1; }
"$py" "$src/tests/compare_backends.py" cpu/type1_s1.h5 gpu/type1_s1.h5
