# Kokkos kernels and structure-of-arrays storage. Depends on Kokkos only.
add_library(cohdem_kernels STATIC
  particles.cpp
  contacts.cpp
  neighbor_list.cpp
  pair_forces.cpp
  integrator.cpp
  chunk_sums.cpp
  snapshot.cpp
  spatial_order.cpp
  static_balance.cpp
  cell_motion.cpp
  team_lists.cpp
  team_size_choice.cpp
  team_steps.cpp
  dem_core.cpp)
target_include_directories(cohdem_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cohdem_kernels PUBLIC Kokkos::kokkos)
target_compile_options(cohdem_kernels PRIVATE ${COHDEM_WARNINGS} -fno-math-errno)
# The cell's motion rounds as the host layers, built for the baseline instruction set, always
# rounded it: no fused multiply-adds (cell_motion.cpp).
if(NOT COHDEM_CUDA)
  set_source_files_properties(cell_motion.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
# Only the kernels: the host layers gain nothing measurable, and GCC 12 warns falsely inside
# Eigen's AVX-512 code.
if(COHDEM_NATIVE AND NOT COHDEM_CUDA)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native COHDEM_HAS_MARCH_NATIVE)
  if(COHDEM_HAS_MARCH_NATIVE)
    target_compile_options(cohdem_kernels PRIVATE -march=native)
  endif()
endif()
