# The state of a run and its records: arrays, records, summaries, rattlers, the finite-value watchdog
# and the checks of a loaded state.
add_library(cohdem_state STATIC state_record.cpp state_summary.cpp fabric.cpp rattlers.cpp finite_watchdog.cpp
                              state_checks.cpp)
target_link_libraries(cohdem_state PUBLIC cohdem_kernels PRIVATE fmt::fmt)
target_compile_options(cohdem_state PRIVATE ${COHDEM_WARNINGS})
