# Each test program is registered once per OpenMP thread count (1 and 2), so every physics
# assertion also runs single- and multi-threaded.
add_library(cohdem_test_main STATIC kokkos_gtest_main.cpp)
target_link_libraries(cohdem_test_main PUBLIC GTest::gtest Kokkos::kokkos)

# cohdem_add_test(NAME SOURCES ... LIBS ...)
function(cohdem_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE cohdem_test_main ${T_LIBS})
  target_compile_options(${name} PRIVATE ${COHDEM_WARNINGS})
  target_compile_definitions(${name} PRIVATE COHDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             COHDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(threads 1 2)
    add_test(NAME ${name}_t${threads} COMMAND ${name})
    # PROCESSORS: `ctest -j2` runs a 2-thread test alone (docs/PERFORMANCE.md, "Under load").
    set_tests_properties(${name}_t${threads} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=${threads};OMP_PROC_BIND=false"
                         PROCESSORS ${threads})
  endforeach()
endfunction()

# Kernel tests.
cohdem_add_test(test_pair_dynamics SOURCES test_pair_dynamics.cpp LIBS cohdem_kernels)
cohdem_add_test(test_contact_law SOURCES test_contact_law.cpp LIBS cohdem_kernels)
cohdem_add_test(test_pair_loops SOURCES test_pair_loops.cpp LIBS cohdem_kernels)
cohdem_add_test(test_neighbor_list SOURCES test_neighbor_list.cpp LIBS cohdem_kernels)
cohdem_add_test(test_conservation SOURCES test_conservation.cpp LIBS cohdem_kernels)
cohdem_add_test(test_spatial_order SOURCES test_spatial_order.cpp LIBS cohdem_kernels)
cohdem_add_test(test_static_balance SOURCES test_static_balance.cpp LIBS cohdem_kernels)
# The contact kernel against golden data of the law (tests/golden/make_contact_golden.py writes it).
set(COHDEM_CONTACT_GOLDEN_FILE "${CMAKE_CURRENT_SOURCE_DIR}/golden/contact_law.txt")
cohdem_add_test(test_contact_golden SOURCES test_contact_golden.cpp LIBS cohdem_kernels)
target_compile_definitions(test_contact_golden PRIVATE COHDEM_CONTACT_GOLDEN="${COHDEM_CONTACT_GOLDEN_FILE}")

# Bitwise determinism across thread counts: the same run with 1 and 2 threads, digests compared.
add_executable(determinism_probe determinism_probe.cpp)
target_link_libraries(determinism_probe PRIVATE cohdem_kernels)
target_compile_options(determinism_probe PRIVATE ${COHDEM_WARNINGS})
foreach(threads 1 2)
  add_test(NAME determinism_run_t${threads} COMMAND determinism_probe digest_t${threads}.txt)
  set_tests_properties(determinism_run_t${threads} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=${threads}"
                       FIXTURES_SETUP determinism_t${threads} PROCESSORS ${threads})
endforeach()
add_test(NAME determinism_same_digest COMMAND ${CMAKE_COMMAND} -E compare_files digest_t1.txt digest_t2.txt)
set_tests_properties(determinism_same_digest PROPERTIES FIXTURES_REQUIRED "determinism_t1;determinism_t2")

# Bytes written per append as a run grows (docs/PERFORMANCE.md): a measurement, not a test.
add_executable(append_bytes_probe append_bytes_probe.cpp)
target_link_libraries(append_bytes_probe PRIVATE cohdem_io)
target_compile_options(append_bytes_probe PRIVATE ${COHDEM_WARNINGS})

# Each host test links the lowest layer that holds what it tests: that it links at all shows
# the layer needs nothing above it (dynamics and protocol link without CHOLMOD, FFTW, OSMesa).
# The include direction and the libraries' link closures are checked from the sources, and
# the check is shown to catch each kind of crossing.
add_test(NAME include_layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py
         ${PROJECT_SOURCE_DIR})
add_test(NAME include_layers_catches COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers_fails.sh
         ${PROJECT_SOURCE_DIR})
# Every document, section heading and repository path that the code, scripts, scenes and docs
# cite resolves, and the check is shown to catch each kind of dead reference.
add_test(NAME doc_references COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_references.py
         ${PROJECT_SOURCE_DIR})
add_test(NAME doc_references_catches COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/doc_references_fails.sh
         ${PROJECT_SOURCE_DIR})
cohdem_add_test(test_run_file SOURCES test_run_file.cpp LIBS cohdem_io cohdem::hdf5)
cohdem_add_test(test_run_identity SOURCES test_run_identity.cpp LIBS cohdem_io cohdem::hdf5)
# The field tables drive every list of the fields (copies, run file, order, watchdog, digest).
cohdem_add_test(test_field_tables SOURCES test_field_tables.cpp LIBS cohdem_io cohdem::hdf5)
# Host-layer tests.
cohdem_add_test(test_stress_control SOURCES test_stress_control.cpp LIBS cohdem_protocol)
cohdem_add_test(test_lockstep SOURCES test_lockstep.cpp LIBS cohdem_protocol)
cohdem_add_test(test_team_steps SOURCES test_team_steps.cpp LIBS cohdem_protocol)
cohdem_add_test(test_remaining_estimate SOURCES test_remaining_estimate.cpp LIBS cohdem_protocol)
cohdem_add_test(test_equilibrium_criterion SOURCES test_equilibrium_criterion.cpp LIBS cohdem_dynamics)
cohdem_add_test(test_damping_gate SOURCES test_damping_gate.cpp LIBS cohdem_dynamics)
cohdem_add_test(test_restart SOURCES test_restart.cpp LIBS cohdem_protocol)
cohdem_add_test(test_stress_path SOURCES test_stress_path.cpp LIBS cohdem_protocol)
cohdem_add_test(test_moduli SOURCES test_moduli.cpp LIBS cohdem_host cohdem_observers)
cohdem_add_test(test_render SOURCES test_render.cpp LIBS cohdem_host)
cohdem_add_test(test_analysis SOURCES test_analysis.cpp LIBS cohdem_host cohdem::hdf5)
cohdem_add_test(test_failure_points SOURCES test_failure_points.cpp LIBS cohdem_analysis)

# The default scene, shortened, through the command-line program.
add_test(NAME e2e_default_scene COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_default_scene.sh
         $<TARGET_FILE:cohdem> ${PROJECT_SOURCE_DIR})
# One thread: its 150 disks run 1.7 times slower on 2 (the fork-join of each kernel outweighs
# its work; docs/PERFORMANCE.md, "Threads per sample"), and determinism across thread counts has
# tests of its own.
set_tests_properties(e2e_default_scene PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false" TIMEOUT 900)
# A campaign in worker processes and over 2 MPI ranks: bitwise the one-process run, resumed
# after a rank is killed (skipped, exit 77, without MPI).
add_test(NAME campaign_processes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_processes.sh $<TARGET_FILE:cohdem>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(campaign_processes PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false" PROCESSORS 2
                     SKIP_RETURN_CODE 77 TIMEOUT 600)
# A GPU build against a CPU build on one short scene (skipped, exit 77, in a CPU build, without a
# GPU, or without COHDEM_CPU_REFERENCE; scripts/gpu_check.sh runs it).
set(COHDEM_CPU_REFERENCE "" CACHE FILEPATH "the cohdem of a CPU build, for the GPU build's backends_agree test")
add_test(NAME backends_agree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/backends_agree.sh $<TARGET_FILE:cohdem>
         ${PROJECT_SOURCE_DIR} $<IF:$<BOOL:${COHDEM_CUDA}>,cuda,cpu> "${COHDEM_CPU_REFERENCE}")
set_tests_properties(backends_agree PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 PROCESSORS 2
                     ENVIRONMENT "OMP_PROC_BIND=false")
# One writer per output folder; SIGINT and SIGTERM stop a run cleanly, and it resumes.
foreach(mode lock signals)
  add_test(NAME stop_and_lock_${mode} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stop_and_lock.sh $<TARGET_FILE:cohdem>
           ${PROJECT_SOURCE_DIR} ${mode})
  set_tests_properties(stop_and_lock_${mode} PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false" PROCESSORS 2 TIMEOUT 400)
endforeach()
# A full disk: a clear error (exit 1) under run, export and render, the files written before
# intact, and a resume once there is room (skipped, exit 77, where a tmpfs cannot be mounted).
add_test(NAME full_disk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh $<TARGET_FILE:cohdem> ${PROJECT_SOURCE_DIR})
set_tests_properties(full_disk PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false" SKIP_RETURN_CODE 77 TIMEOUT 300)
# The installed program (cmake --install), moved and run outside every tree: the plots of its run
# and of `cohdem plot`, drawn by the plot script installed beside it.
add_test(NAME install_tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_tree.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
         ${PROJECT_SOURCE_DIR})
set_tests_properties(install_tree PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false")
# The h5py example of docs/FILE_FORMAT.md runs as written on a fresh run file.
add_test(NAME file_format_example COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/file_format_example.sh $<TARGET_FILE:cohdem>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(file_format_example PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
add_test(NAME bench_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke.sh $<TARGET_FILE:cohdem>)
set_tests_properties(bench_smoke PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false"
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors.sh $<TARGET_FILE:cohdem> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_errors PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false")
# The input corpus (tests/corpus/): malformed scenes and command lines, each refused with exit
# status 2 naming the key or option and writing nothing, and extreme but legal scenes run to their
# end; never a crash or a hang. Prints the counts refused / run / crashed / hung.
add_test(NAME input_corpus COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_corpus.py
         $<TARGET_FILE:cohdem>)
set_tests_properties(input_corpus PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false" TIMEOUT 300)
# The exports for the viewers and LAMMPS (docs/EXPORT.md), read back by ParaView's XDMF reader, by
# LAMMPS and by h5py; a run started from a LAMMPS data file; the forces of one state against
# LAMMPS's. Skipped (exit 77) without ParaView's Python modules or `lmp`.
foreach(name export_xdmf export_lammps lammps_forces)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE:cohdem> ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false" SKIP_RETURN_CODE 77
                       TIMEOUT 300)
endforeach()
cohdem_add_test(test_scene SOURCES test_scene.cpp LIBS cohdem_scene)
# The contact parameters' table drives every list of them (batch grouping, scene, golden data).
cohdem_add_test(test_contact_param_table SOURCES test_contact_param_table.cpp LIBS cohdem_scene)
target_compile_definitions(test_contact_param_table PRIVATE COHDEM_CONTACT_GOLDEN="${COHDEM_CONTACT_GOLDEN_FILE}")
cohdem_add_test(test_stability_estimate SOURCES test_stability_estimate.cpp LIBS cohdem_scene)
cohdem_add_test(test_run_failures SOURCES test_run_failures.cpp LIBS cohdem_protocol)
# The sheared cell: stress and mixed control of sigma_12, re-mapping, mirror symmetry, C66.
cohdem_add_test(test_sheared_cell SOURCES test_sheared_cell.cpp LIBS cohdem_protocol cohdem_elastic)
add_test(NAME scenes_validate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenes_validate.sh $<TARGET_FILE:cohdem>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(scenes_validate PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
# Stability at the extremes (docs/ACCURACY.md): the fast cells of scripts/extremes.sh, each of
# which must equilibrate, report its budget missed or stop with a message; never crash, hang or
# save a NaN. `ctest -L extremes`.
add_test(NAME extremes_fast COMMAND ${PROJECT_SOURCE_DIR}/scripts/extremes.sh $<TARGET_FILE:cohdem> --fast)
set_tests_properties(extremes_fast PROPERTIES LABELS extremes TIMEOUT 300
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false")
# Short preparations and programs: minutes, so run once, with 2 threads.
add_executable(test_loading_program test_loading_program.cpp)
target_link_libraries(test_loading_program PRIVATE cohdem_test_main cohdem_protocol)
target_compile_options(test_loading_program PRIVATE ${COHDEM_WARNINGS})
target_compile_definitions(test_loading_program PRIVATE COHDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME test_loading_program COMMAND test_loading_program)
# One thread, as e2e_default_scene: samples of 100-200 disks.
set_tests_properties(test_loading_program PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false" TIMEOUT 1800)
# The stress control's own parameter at its limit (docs/VALIDATION.md): the first state of small
# type-1 samples under two light cells moves by less than the scatter between seeds.
# `ctest -L validation`.
add_test(NAME control_limit COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/control_limit.py $<TARGET_FILE:cohdem>)
set_tests_properties(control_limit PROPERTIES LABELS validation TIMEOUT 600
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false")
