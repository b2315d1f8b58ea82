#!/usr/bin/env bash
# Builds Kokkos from Debian's trilinos source package (bookworm ships Kokkos 3.4.1 inside it).
# usage: scripts/build_kokkos.sh openmp|cuda CACHE_DIR   -> installs into CACHE_DIR/kokkos-BACKEND
set -euo pipefail
backend=$1
cache=$2
root=$(cd "$(dirname "$0")/.." && pwd)
say() { printf '[kokkos] %s\n' "$*"; }
sudo_if() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }
mkdir -p "$cache"
src="$cache/kokkos-src"

if [ ! -f "$src/CMakeLists.txt" ]; then
  if ! apt-get source --print-uris trilinos 2>/dev/null | grep -q orig; then
    say "adding a deb-src entry for bookworm"
    printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: bookworm\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' |
      sudo_if tee /etc/apt/sources.list.d/cohdem-deb-src.sources >/dev/null
    sudo_if apt-get update -qq
  fi
  dl="$cache/trilinos-download"
  mkdir -p "$dl"
  say "downloading the trilinos source package"
  (cd "$dl" && apt-get source --download-only -qq trilinos)
  tarball=$(ls "$dl"/trilinos_*.orig.tar.* | head -n 1)
  say "extracting packages/kokkos from $(basename "$tarball")"
  rm -rf "$cache/kokkos-extract" && mkdir -p "$cache/kokkos-extract"
  tar -xf "$tarball" -C "$cache/kokkos-extract" --wildcards '*/packages/kokkos/*'
  rm -rf "$src"
  mv "$(dirname "$(find "$cache/kokkos-extract" -path '*/packages/kokkos/CMakeLists.txt' | head -n 1)")" "$src"
  rm -rf "$cache/kokkos-extract" "$dl"
fi

opts=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$cache/kokkos-$backend"
  -DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_OPENMP=ON -DBUILD_SHARED_LIBS=OFF
  -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DKokkos_ENABLE_TESTS=OFF -DKokkos_ENABLE_EXAMPLES=OFF)
bdir="$cache/kokkos-build-$backend"
if [ "$backend" = cuda ]; then
  nvcc=${CUDACXX:-/usr/local/cuda/bin/nvcc}
  [ -x "$nvcc" ] || { echo "build_kokkos.sh: no nvcc at $nvcc" >&2; exit 1; }
  work="$cache/kokkos-src-cuda"
  rm -rf "$work" && cp -r "$src" "$work"
  say "patching Kokkos 3.4 for CUDA 13"
  python3 "$root/scripts/patch_kokkos_cuda13.py" "$work"
  src=$work
  export PATH="$(dirname "$nvcc"):$PATH"
  export NVCC_WRAPPER_DEFAULT_COMPILER=g++
  opts+=(-DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ARCH_AMPERE80=ON
    -DCMAKE_CXX_COMPILER="$src/bin/nvcc_wrapper"
    "-DCMAKE_CXX_FLAGS=-arch=sm_80 -Xcompiler -Wno-deprecated-declarations")
fi
# run LOG CMD...: CMD's output goes to LOG (nvcc's warnings come on stderr); on failure, show
# its end and stop.
run() {
  local log=$1; shift
  "$@" >"$log" 2>&1 || { tail -n 40 "$log" >&2; echo "build_kokkos.sh: failed, see $log" >&2; exit 1; }
}
say "building Kokkos ($backend), logs in $cache/kokkos-$backend-*.log"
start=$SECONDS
rm -rf "$bdir"
run "$cache/kokkos-$backend-configure.log" cmake -S "$src" -B "$bdir" "${opts[@]}"
run "$cache/kokkos-$backend-build.log" cmake --build "$bdir" -j "${COHDEM_BUILD_JOBS:-$(nproc)}"
rm -rf "$cache/kokkos-$backend"
run "$cache/kokkos-$backend-install.log" cmake --install "$bdir"
rm -rf "$bdir"
say "installed into $cache/kokkos-$backend ($((SECONDS - start)) s)"
