# One sample in time: cell control, the equilibrium criterion, the simulation driver.
add_library(cohdem_dynamics STATIC cell_control.cpp equilibrium.cpp interruption.cpp lockstep.cpp relaxation.cpp
            simulation.cpp)
target_link_libraries(cohdem_dynamics PUBLIC cohdem_scene cohdem_state)
target_compile_options(cohdem_dynamics PRIVATE ${COHDEM_WARNINGS})
