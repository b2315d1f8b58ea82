# Every third-party dependency of the project, found in one place.
find_package(Kokkos REQUIRED)
message(STATUS "Kokkos ${Kokkos_VERSION} from ${Kokkos_DIR}")
if(NOT COHDEM_CUDA AND NOT Kokkos_ENABLE_OPENMP AND NOT KOKKOS_ENABLE_OPENMP)
  kokkos_check(DEVICES OpenMP RETURN_VALUE cohdem_has_openmp)
  if(NOT cohdem_has_openmp)
    message(WARNING "this Kokkos has no OpenMP backend: the CPU build runs on one thread")
  endif()
endif()
if(COHDEM_CUDA)
  kokkos_check(DEVICES Cuda)
endif()

find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(COHDEM_CUDA)
  # nvcc's front end on Eigen's headers (defaulted functions marked host and device, host and
  # constexpr host functions called from them): diagnostics of Eigen, not of this code.
  set_property(TARGET Eigen3::Eigen APPEND PROPERTY INTERFACE_COMPILE_OPTIONS
               "SHELL:-Xcudafe --diag_suppress=20012" "SHELL:-Xcudafe --diag_suppress=20014"
               "SHELL:-Xcudafe --diag_suppress=20015")
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PNG REQUIRED)
# SHA-256 of the run files (host/io/sha256.hpp).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Freetype REQUIRED)
find_package(tomlplusplus REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# SuiteSparse 5 (Debian 12) ships no CMake config: find CHOLMOD and its companions by hand.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(cohdem::cholmod INTERFACE IMPORTED)
target_include_directories(cohdem::cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(cohdem::cholmod INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})

add_library(cohdem::hdf5 INTERFACE IMPORTED)
target_include_directories(cohdem::hdf5 INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(cohdem::hdf5 INTERFACE ${HDF5_C_LIBRARIES})
target_compile_definitions(cohdem::hdf5 INTERFACE ${HDF5_DEFINITIONS})

# MPI ensembles of samples (`mpirun -np K cohdem run`): optional; Open MPI from Debian.
option(COHDEM_WITH_MPI "MPI ensembles of samples where an MPI is found" ON)
set(COHDEM_MPI OFF)
if(COHDEM_WITH_MPI AND NOT COHDEM_CUDA)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(COHDEM_MPI ON)
  else()
    message(STATUS "no MPI found: cohdem runs as one process (install libopenmpi-dev for ensembles)")
  endif()
endif()

if(COHDEM_TESTS)
  find_package(GTest REQUIRED)
endif()
