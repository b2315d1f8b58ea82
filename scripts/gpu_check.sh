#!/usr/bin/env bash
# The GPU checks of one session with a device, prepared to run unattended: the CUDA build and a
# CPU build beside it (the reference of ctest's backends_agree), ctest on the GPU, and
# `cohdem bench` on the GPU at N = 10976, 113400 and 1020600 and at B x 1400 batched (B = 1, 4,
# 16). The machine needs the Debian packages of scripts/setup.sh and the CUDA toolkit, not a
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
  timeout 60 "${bench[@]}" --sizes 10976,113400,1020600 --steps 500 > "$out/bench_sizes.txt" 2>&1 || status=1
  timeout 60 "${bench[@]}" --sizes 1400 --batch 1,4,16 --steps 500 > "$out/bench_batch.txt" 2>&1 || status=1
  cat "$out/bench_sizes.txt" "$out/bench_batch.txt"
  return $status
}

case $phase in
  build) build ;;
  test) run_tests ;;
  all) build && run_tests ;;
  *) echo "usage: scripts/gpu_check.sh build|test|all [OUT]" >&2; exit 2 ;;
esac
