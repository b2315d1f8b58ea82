# States to pictures: the force network, displacements and increments, drawn by render/.
add_library(cohdem_pictures STATIC network_picture.cpp state_picture.cpp)
target_link_libraries(cohdem_pictures PUBLIC cohdem_io cohdem_render PRIVATE cohdem_elastic fmt::fmt)
target_compile_options(cohdem_pictures PRIVATE ${COHDEM_WARNINGS})
