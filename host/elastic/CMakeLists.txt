# The elastic response of a state: contact network, stiffness matrix, CHOLMOD, moduli.
add_library(cohdem_elastic STATIC elastic_network.cpp stiffness_matrix.cpp cholmod_solver.cpp moduli.cpp
            state_moduli.cpp)
# Eigen and CHOLMOD appear in the headers (stiffness_matrix.hpp, cholmod_solver.hpp).
target_link_libraries(cohdem_elastic PUBLIC cohdem_scene cohdem_state Eigen3::Eigen cohdem::cholmod)
target_compile_options(cohdem_elastic PRIVATE ${COHDEM_WARNINGS})
