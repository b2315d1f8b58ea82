#!/usr/bin/env bash
# The GPU checks of one session with a device, prepared to run unattended: the CUDA build and a
# CPU build beside it (the reference of ctest's backends_agree), ctest on the GPU, and
# `cohdem bench` on the GPU: the device-wide path at N = 10976, 113400 and 1020600, and both
# paths at B x 1400 batched (B = 1 to 1024; the team path, a thread block per sample, is the one
# meant to fill the device), then the campaign of the model's seed (17 samples per material,
# both materials, compression and decompression) timed as one batch. The machine needs the Debian packages of scripts/setup.sh and the CUDA toolkit, not a
# package registry: Kokkos comes built, from .device/kokkos-cuda and .device/kokkos-openmp
# (copies of ~/.cache/cohdem/kokkos-*, which scripts/setup.sh --cuda and setup.sh leave there),
# or from KOKKOS_CUDA and KOKKOS_OPENMP.
# usage: scripts/gpu_check.sh build|test|all [OUT]   (OUT: the folder of the logs, default out/gpu)
# "build" takes about 4 min on 16 cores, "test" under 10 min; each fits one device call.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
phase=${1:-all}
out=${2:-$root/out/gpu}
mkdir -p "$out"
kokkos_cuda=${KOKKOS_CUDA:-$root/.device/kokkos-cuda}
kokkos_openmp=${KOKKOS_OPENMP:-$root/.device/kokkos-openmp}
export PATH=/usr/local/cuda/bin:$PATH
jobs=$(nproc)

build() {
  for k in "$kokkos_cuda" "$kokkos_openmp"; do
    [ -d "$k/lib/cmake/Kokkos" ] || [ -d "$k/lib64/cmake/Kokkos" ] ||
      { echo "gpu_check.sh: no Kokkos install at $k" >&2; exit 1; }
  done
  cmake -S "$root" -B "$root/build-cpu" -DCMAKE_BUILD_TYPE=Release -DKokkos_ROOT="$kokkos_openmp" > "$out/configure_cpu.log"
  cmake --build "$root/build-cpu" -j "$jobs" --target cohdem > "$out/build_cpu.log" 2>&1 ||
    { tail -40 "$out/build_cpu.log"; exit 1; }
  cmake -S "$root" -B "$root/build-cuda" -DCMAKE_BUILD_TYPE=Release -DKokkos_ROOT="$kokkos_cuda" \
    -DCMAKE_CXX_COMPILER="$kokkos_cuda/bin/nvcc_wrapper" -DCOHDEM_CUDA=ON \
    -DCOHDEM_CPU_REFERENCE="$root/build-cpu/apps/cohdem" > "$out/configure_cuda.log"
  cmake --build "$root/build-cuda" -j "$jobs" > "$out/build_cuda.log" 2>&1 || { tail -40 "$out/build_cuda.log"; exit 1; }
  echo "gpu_check.sh: built build-cpu (cohdem) and build-cuda"
}

run_tests() {
  nvidia-smi > "$out/nvidia-smi.txt" 2>&1 || { echo "gpu_check.sh: no GPU (nvidia-smi failed)" >&2; exit 1; }
  local status=0
  (cd "$root/build-cuda" && timeout 420 ctest -j 4 --output-on-failure > "$out/ctest_cuda.log" 2>&1) || status=$?
  tail -15 "$out/ctest_cuda.log"
  local bench=("$root/build-cuda/apps/cohdem" bench --states A-cohesive --thread-counts 1 --repeats 3)
  # Targets (issue of the team path): >= 5e8 particle-steps/s batched, >= 1e9 at N >= 1e6.
  timeout 60 "${bench[@]}" --paths device --sizes 10976,98784,1020600 --steps 500 > "$out/bench_sizes.txt" 2>&1 ||
    status=1
  timeout 150 "${bench[@]}" --paths team,device --sizes 1400 --batch 1,16,128,512,1024 --steps 500 \
    > "$out/bench_batch.txt" 2>&1 || status=1
  # The crossover of the two paths for a lone sample, and for a batch of 64.
  timeout 90 "${bench[@]}" --paths team,device --sizes 5600,10976,98784 --batch 1,64 --steps 300 \
    > "$out/bench_crossover.txt" 2>&1 || status=1
  cat "$out/bench_sizes.txt" "$out/bench_batch.txt" "$out/bench_crossover.txt"
  # The seed's campaign in one batch: time to the last state (target under 10 minutes).
  local campaign="$out/campaign"
  rm -rf "$campaign"
  (time timeout 300 "$root/build-cuda/apps/cohdem" run "$root/scenes/seed_campaign.toml" -o "$campaign" \
     --batch 34) > "$out/campaign.txt" 2>&1 || status=1
  tail -5 "$out/campaign.txt"
  return $status
}

case $phase in
  build) build ;;
  test) run_tests ;;
  all) build && run_tests ;;
  *) echo "usage: scripts/gpu_check.sh build|test|all [OUT]" >&2; exit 2 ;;
esac
