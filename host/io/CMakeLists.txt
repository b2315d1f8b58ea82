# Files: the HDF5 run file (states, moduli, time series), the campaign summary, and the exports
# for viewers and for LAMMPS (XDMF, LAMMPS dumps and data files).
add_library(cohdem_io STATIC run_file.cpp run_file_states.cpp run_file_moduli.cpp run_file_identity.cpp
            run_file_checks.cpp file_seal.cpp hdf5_probe.cpp sha256.cpp safe_replace.cpp campaign_summary.cpp text_output.cpp xdmf_export.cpp lammps_dump.cpp lammps_data_file.cpp)
target_link_libraries(cohdem_io PUBLIC cohdem_scene cohdem_state PRIVATE cohdem::hdf5 OpenSSL::Crypto fmt::fmt)
target_compile_options(cohdem_io PRIVATE ${COHDEM_WARNINGS})
