# The cohdem command-line program, one command_*.cpp per subcommand.
set(app_sources main.cpp exit_status.cpp global_options.cpp core_count.cpp ensemble.cpp cli_checks.cpp command_bench.cpp
    bench/lammps_data.cpp bench/workloads.cpp)
list(APPEND app_sources command_run.cpp campaign_workers.cpp output_lock.cpp stop_signals.cpp command_info.cpp command_repair.cpp command_export.cpp command_moduli.cpp command_render.cpp
     command_analyze.cpp command_plot.cpp bench/moduli_bench.cpp bench/render_bench.cpp bench/peer_states.cpp)
add_executable(cohdem ${app_sources})
target_include_directories(cohdem PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cohdem PRIVATE cohdem_kernels CLI11::CLI11 fmt::fmt)
# The benchmark's peer states (bench/peers/lammps), unpacked once into the build tree.
# A stamp, not the files, marks the unpacking: tar keeps the files' own (older) times.
set(COHDEM_PEER_DATA_DIR ${CMAKE_BINARY_DIR}/peers/lammps/data)
set(peer_archive ${CMAKE_CURRENT_SOURCE_DIR}/bench/peers/lammps/data.tar.xz)
set(peer_stamp ${CMAKE_BINARY_DIR}/peers/lammps/unpacked.stamp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${peer_archive})
if(${peer_archive} IS_NEWER_THAN ${peer_stamp})
  file(ARCHIVE_EXTRACT INPUT ${peer_archive} DESTINATION ${CMAKE_BINARY_DIR}/peers/lammps)
  file(TOUCH ${peer_stamp})
endif()
target_compile_definitions(cohdem PRIVATE COHDEM_PEER_DATA_DIR="${COHDEM_PEER_DATA_DIR}")
# The observers of a scene, wired into the sample runner: also linked by the tests that run
# whole samples.
add_library(cohdem_observers STATIC state_observers.cpp plot_runs.cpp program_files.cpp)
target_link_libraries(cohdem_observers PUBLIC cohdem_protocol PRIVATE cohdem_elastic cohdem_analysis cohdem_pictures
                      fmt::fmt)
target_compile_options(cohdem_observers PRIVATE ${COHDEM_WARNINGS})
target_link_libraries(cohdem PRIVATE cohdem_host cohdem_observers)
# MPI ensembles (ensemble.hpp) where an MPI is found; without it the program is one process.
if(COHDEM_MPI)
  target_link_libraries(cohdem PRIVATE MPI::MPI_CXX)
  target_compile_definitions(cohdem PRIVATE COHDEM_WITH_MPI)
endif()
target_compile_options(cohdem PRIVATE ${COHDEM_WARNINGS})

# The files the program runs beside itself, found from its own path as PREFIX/share/cohdem
# (program_files.hpp): installed there, and linked there in the build tree, so that the program
# built here runs the source tree's script as edited and an installed or moved one needs no tree.
set(COHDEM_PROGRAM_FILES ${PROJECT_SOURCE_DIR}/scripts/plot_run.py)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/cohdem)
foreach(program_file ${COHDEM_PROGRAM_FILES})
  get_filename_component(name ${program_file} NAME)
  file(CREATE_LINK ${program_file} ${CMAKE_BINARY_DIR}/share/cohdem/${name} SYMBOLIC COPY_ON_ERROR)
endforeach()
install(TARGETS cohdem RUNTIME DESTINATION bin)
install(FILES ${COHDEM_PROGRAM_FILES} DESTINATION share/cohdem)
