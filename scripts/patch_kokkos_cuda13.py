#!/usr/bin/env python3
"""Patches a copy of the Kokkos 3.4.1 source tree so that it builds with CUDA 13.

usage: patch_kokkos_cuda13.py KOKKOS_SRC_DIR

Kokkos 3.4 predates CUDA 13: 1 and 2 are compile errors with CUDA 13, 3 is about nvcc_wrapper.

1. core/src/Cuda/Kokkos_Cuda_Half.hpp, the "CUDA 11.1 versions" of cast_from_half<T>():
   they pass a Kokkos::Experimental::half_t straight to __half2float(), __half2int_rz(), ...
   half_t only converts to __half explicitly (`explicit operator impl_type()`), and with
   CUDA 13 nvcc stops there ("no suitable user-defined conversion from half_t to __half"),
   so every call must say half_t::impl_type(val). cast_from_half<double>() calls __half2double(), which CUDA 13
   does not declare: go through float instead (half -> float -> double is exact).
   That branch also never defines cast_to_half(bool) and cast_from_half<bool>() (the pre-11.1
   branch does), which half_t's bool conversions use: nvcc and g++ then warn "referenced but
   not defined" several times in every file that includes Kokkos_Core.hpp, and using them
   would fail to link. Define them as the pre-11.1 branch does, through float.

2. core/src/Cuda/Kokkos_CudaSpace.cpp, cuda_prefetch_pointer(): CUDA 13 changed
   cudaMemPrefetchAsync(ptr, bytes, int device, stream) to
   cudaMemPrefetchAsync(ptr, bytes, cudaMemLocation location, unsigned flags, stream).
   Build a device cudaMemLocation for CUDA >= 13 and keep the old call otherwise.

3. bin/nvcc_wrapper (installed with Kokkos, used as the project's compiler) falls back to
   -arch=sm_35 when no -arch is given, e.g. in CMake's compiler checks; CUDA 13 supports
   sm_75 and newer only. Default to sm_80, the architecture Kokkos is built for
   (-arch=sm_80 embeds sm_80 SASS plus compute_80 PTX, which the driver JITs for sm_90).
   It also only understands "-Xcompiler ARGS" and hands nvcc's "-Xcompiler=ARGS" form (which
   the project's CMakeLists uses for its CUDA warning flags) to g++ as is, which g++ rejects:
   accept that form too. (Not CUDA 13 specific, but this is the one nvcc_wrapper patch.)

Every change is an exact text replacement that must match the expected number of times;
anything else (a different Kokkos version, a half-applied patch) stops with an error.
A patched file carries a marker line, so running the script twice changes nothing.
"""
import pathlib
import sys

MARKER = "cohdem: patched for CUDA 13 by scripts/patch_kokkos_cuda13.py"

HALF_FROM = [
    ("return __half2float(val);", "return __half2float(half_t::impl_type(val));"),
    ("return __half2double(val);",
     "return static_cast<T>(__half2float(half_t::impl_type(val)));"),
] + [
    (f"return __half2{t}_rz(val);", f"return __half2{t}_rz(half_t::impl_type(val));")
    for t in ("short", "ushort", "int", "uint", "ll", "ull")
] + [
    ("""#else  // CUDA 11.1 versions follow
""", """#else  // CUDA 11.1 versions follow

KOKKOS_INLINE_FUNCTION
half_t cast_to_half(bool val) { return cast_to_half(static_cast<float>(val)); }
template <class T>
KOKKOS_INLINE_FUNCTION std::enable_if_t<std::is_same<T, bool>::value, T>
cast_from_half(half_t val) {
  return static_cast<T>(cast_from_half<float>(val));
}
"""),
]

PREFETCH_OLD = """\
    CUDA_SAFE_CALL(cudaMemPrefetchAsync(ptr, bytes, space.cuda_device(),
                                        space.cuda_stream()));
"""
PREFETCH_NEW = """\
#if CUDA_VERSION >= 13000
    cudaMemLocation location{};
    location.type = cudaMemLocationTypeDevice;
    location.id   = space.cuda_device();
    CUDA_SAFE_CALL(
        cudaMemPrefetchAsync(ptr, bytes, location, 0, space.cuda_stream()));
#else
    CUDA_SAFE_CALL(cudaMemPrefetchAsync(ptr, bytes, space.cuda_device(),
                                        space.cuda_stream()));
#endif
"""

PATCHES = {
    "core/src/Cuda/Kokkos_Cuda_Half.hpp": HALF_FROM,
    "core/src/Cuda/Kokkos_CudaSpace.cpp": [(PREFETCH_OLD, PREFETCH_NEW)],
    "bin/nvcc_wrapper": [
        ('default_arch="sm_35"\n', 'default_arch="sm_80"\n'),
        ("""  #strip -Xcompiler because we add it
  -Xcompiler)
""", """  #nvcc's -Xcompiler=ARG[,ARG...] form: collect ARGs like those of -Xcompiler ARG
  -Xcompiler=*|--compiler-options=*)
    if [ $first_xcompiler_arg -eq 1 ]; then
      xcompiler_args="${1#*=}"
      first_xcompiler_arg=0
    else
      xcompiler_args="$xcompiler_args,${1#*=}"
    fi
    ;;
  #strip -Xcompiler because we add it
  -Xcompiler)
"""),
    ],
}


def fail(msg):
    sys.exit(f"patch_kokkos_cuda13.py: {msg}")


def patch_file(path, replacements):
    text = path.read_text()
    if MARKER in text:
        print(f"[patch] {path.name}: already patched")
        return
    for old, new in replacements:
        n = text.count(old)
        if n != 1:
            fail(f"{path}: expected the text below exactly once, found it {n} times "
                 f"(not Kokkos 3.4.1?):\n{old}")
        text = text.replace(old, new)
    comment = "#" if path.suffix not in (".hpp", ".cpp") else "//"
    if text.startswith("#!"):  # keep a script's shebang on the first line
        first, rest = text.split("\n", 1)
        path.write_text(f"{first}\n{comment} {MARKER}\n{rest}")
    else:
        path.write_text(f"{comment} {MARKER}\n{text}")
    print(f"[patch] {path.name}: {len(replacements)} change(s)")


def main():
    if len(sys.argv) != 2:
        fail("usage: patch_kokkos_cuda13.py KOKKOS_SRC_DIR")
    src = pathlib.Path(sys.argv[1])
    version = src / "core/src/Kokkos_Macros.hpp"
    if not (src / "CMakeLists.txt").is_file() or not version.is_file():
        fail(f"{src} is not a Kokkos source tree")
    for rel, replacements in PATCHES.items():
        path = src / rel
        if not path.is_file():
            fail(f"{path} not found")
        patch_file(path, replacements)


if __name__ == "__main__":
    main()
