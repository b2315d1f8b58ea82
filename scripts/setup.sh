#!/usr/bin/env bash
# Sets up cohdem on Debian 12: Debian packages, Kokkos (OpenMP, optionally CUDA) built from
# Debian's own trilinos source when no suitable Kokkos is found, then a Release build.
#
# usage: scripts/setup.sh [--cuda] [--no-build] [--build-dir DIR]
#   Kokkos_ROOT=/path  use that Kokkos install instead of building one
#   COHDEM_CACHE=/path where built Kokkos installs are kept (default ~/.cache/cohdem)
#   COHDEM_BUILD_JOBS=J compile jobs (default: one per core)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
cache=${COHDEM_CACHE:-$HOME/.cache/cohdem}
backend=openmp
build_project=1
build_dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --cuda) backend=cuda ;;
    --no-build) build_project=0 ;;
    --build-dir) build_dir=$2; shift ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done
if [ -z "$build_dir" ]; then
  build_dir="$root/build"
  [ $backend = openmp ] || build_dir="$root/build-$backend"
fi

say() { printf '[setup] %s\n' "$*"; }
sudo_if() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

packages=(build-essential cmake pkg-config dpkg-dev xz-utils
  libeigen3-dev libsuitesparse-dev libfftw3-dev libosmesa6-dev libhdf5-dev libpng-dev libssl-dev
  libfreetype-dev fonts-dejavu-core
  libcli11-dev libtomlplusplus-dev libfmt-dev
  libopenmpi-dev openmpi-bin
  libgtest-dev libgmock-dev python3-matplotlib python3-h5py python3-numpy python3-scipy
  python3-paraview lammps)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing Debian packages: ${missing[*]}"
  sudo_if apt-get update -qq
  DEBIAN_FRONTEND=noninteractive sudo_if apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# A Kokkos is suitable when its config exists and it enables the backend we need.
kokkos_has_backend() {  # prefix backend
  local h
  h=$(find "$1" -name KokkosCore_config.h 2>/dev/null | head -n 1)
  [ -n "$h" ] || return 1
  case "$2" in
    openmp) grep -q '^#define KOKKOS_ENABLE_OPENMP' "$h" ;;
    cuda) grep -q '^#define KOKKOS_ENABLE_CUDA' "$h" ;;
  esac
}

if [ $backend = cuda ]; then
  # nvcc_wrapper calls the nvcc on PATH: the CUDA toolkit need not be on it already.
  nvcc=${CUDACXX:-$(command -v nvcc || echo /usr/local/cuda/bin/nvcc)}
  [ -x "$nvcc" ] || { echo "setup.sh: --cuda needs the CUDA toolkit: no nvcc at $nvcc (set CUDACXX)" >&2; exit 1; }
  export CUDACXX=$nvcc PATH="$(dirname "$nvcc"):$PATH"
fi

kokkos_prefix=""
if [ -n "${Kokkos_ROOT:-}" ]; then
  kokkos_has_backend "$Kokkos_ROOT" $backend ||
    { echo "setup.sh: Kokkos_ROOT=$Kokkos_ROOT has no $backend backend" >&2; exit 1; }
  kokkos_prefix=$Kokkos_ROOT
  say "using Kokkos from Kokkos_ROOT=$kokkos_prefix"
else
  kokkos_prefix="$cache/kokkos-$backend"
  # A cached CUDA Kokkos must be one that build_kokkos.sh patched (patch_kokkos_cuda13.py).
  if kokkos_has_backend "$kokkos_prefix" $backend &&
     { [ $backend != cuda ] || grep -q 'cohdem: patched for CUDA 13' "$kokkos_prefix/bin/nvcc_wrapper"; }; then
    say "reusing Kokkos ($backend) in $kokkos_prefix"
  else
    "$root/scripts/build_kokkos.sh" $backend "$cache"
  fi
fi

[ $build_project = 1 ] || exit 0
cxx_args=()
if [ $backend = cuda ]; then
  cxx_args=(-DCMAKE_CXX_COMPILER="$kokkos_prefix/bin/nvcc_wrapper" -DCOHDEM_CUDA=ON)
fi
say "configuring $build_dir"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DKokkos_ROOT="$kokkos_prefix" "${cxx_args[@]}" >/dev/null
say "building"
cmake --build "$build_dir" -j "${COHDEM_BUILD_JOBS:-$(nproc)}"
say "done: $build_dir"
