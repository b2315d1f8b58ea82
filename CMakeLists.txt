cmake_minimum_required(VERSION 3.18)
project(cohdem VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# COHDEM_CUDA: the whole project (kernels, host layers, the program, the tests) compiled by
# nvcc_wrapper for a CUDA-enabled Kokkos. The scene layer, which runs no kernel and reads TOML
# through toml++ (which nvcc cannot parse), is compiled by the host compiler alone.
option(COHDEM_CUDA "Build the CUDA variant" OFF)
option(COHDEM_TESTS "Build the tests" ON)
# COHDEM_NATIVE: the kernels compiled for the instruction set of the machine that builds them
# (-march=native). What pays is the fused multiply-add that baseline x86-64 lacks: 5-10% on the
# step (docs/PERFORMANCE.md), with results that differ from a baseline build by rounding. The
# binaries then run on that kind of CPU only: turn it off to build for another machine. The
# CUDA variant leaves it to nvcc.
option(COHDEM_NATIVE "Compile the kernels for this machine's CPU (-march=native)" ON)

include(cmake/Dependencies.cmake)

# nvcc_wrapper forwards these to the host compiler in the CUDA variant.
set(COHDEM_WARNINGS -Wall -Wextra)

# COHDEM_UNITY: the host layers, the renderer and the program compiled as a few large translation
# units (CMake's unity build, 8 files a unit). In the CUDA variant every file pays nvcc's own pass
# over the Kokkos headers, most of its compile time (docs/PERFORMANCE.md, "Compile times"), so
# it is on there by default; off otherwise, where an edit then recompiles one file. The kernels
# and the tests stay a file a unit: merged kernels could be inlined across files, which moves
# their rounding.
option(COHDEM_UNITY "Unity build of the host layers and the program" ${COHDEM_CUDA})

add_subdirectory(kernels)
set(CMAKE_UNITY_BUILD ${COHDEM_UNITY})
add_subdirectory(host)
add_subdirectory(render)
add_subdirectory(apps)
set(CMAKE_UNITY_BUILD OFF)
if(COHDEM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
