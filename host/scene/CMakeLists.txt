# Scenes: TOML reading and validation, the derived scales (T0, F1, the zero force).
add_library(cohdem_scene STATIC scene.cpp read_path.cpp)
target_link_libraries(cohdem_scene PUBLIC cohdem_kernels PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
target_compile_options(cohdem_scene PRIVATE ${COHDEM_WARNINGS})
# toml++ does not compile through nvcc: in the CUDA variant the scene is host code for the host
# compiler (it runs no kernel).
if(COHDEM_CUDA)
  target_compile_options(cohdem_scene PRIVATE --host-only)
endif()
