# Files: the HDF5 run file (states, moduli, time series) and the campaign summary.
add_library(cohdem_io STATIC run_file.cpp run_file_moduli.cpp campaign_summary.cpp)
target_link_libraries(cohdem_io PUBLIC cohdem_scene cohdem_state PRIVATE cohdem::hdf5 fmt::fmt)
target_compile_options(cohdem_io PRIVATE ${COHDEM_WARNINGS})
