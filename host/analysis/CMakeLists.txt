# The measurements of MODEL.md section 7: density field (FFTW), structure, the consolidation fit,
# their records in the run file.
add_library(cohdem_analysis STATIC density_field.cpp state_analysis.cpp consolidation_fit.cpp
            consolidation_joint_fit.cpp consolidation_profile.cpp run_file_analysis.cpp run_analysis.cpp
            failure_points.cpp)
# run_file_analysis.cpp writes through io's HDF5 helpers (host/io/run_file_hdf5.hpp).
target_link_libraries(cohdem_analysis PUBLIC cohdem_io PRIVATE PkgConfig::FFTW3 Eigen3::Eigen cohdem::hdf5 fmt::fmt)
target_compile_options(cohdem_analysis PRIVATE ${COHDEM_WARNINGS})
