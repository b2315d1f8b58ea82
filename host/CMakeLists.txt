# Host layer: stress control, equilibrium, programs, scenes, HDF5 output (later: stiffness
# matrix with CHOLMOD/Eigen, analysis with FFTW).
add_library(cohdem_host STATIC
  cell_control.cpp
  equilibrium.cpp
  random_sample.cpp
  preparation.cpp
  loading_program.cpp
  sample_run.cpp
  campaign.cpp
  run_file.cpp
  run_file_moduli.cpp
  elastic_network.cpp
  rattlers.cpp
  state_analysis.cpp
  density_field.cpp
  consolidation_fit.cpp
  consolidation_joint_fit.cpp
  consolidation_profile.cpp
  run_file_analysis.cpp
  run_analysis.cpp
  stiffness_matrix.cpp
  cholmod_solver.cpp
  moduli.cpp
  state_moduli.cpp
  state_picture.cpp
  simulation.cpp
  finite_watchdog.cpp
  scene.cpp
)
target_link_libraries(cohdem_host PUBLIC cohdem_kernels cohdem_render cohdem::hdf5 tomlplusplus::tomlplusplus
  Eigen3::Eigen cohdem::cholmod PkgConfig::FFTW3 fmt::fmt)
target_compile_options(cohdem_host PRIVATE ${COHDEM_WARNINGS})
# The plot script is run from the source tree.
target_compile_definitions(cohdem_host PRIVATE COHDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
