# The host layer, one library per folder, each over the ones below it (docs/ARCHITECTURE.md,
# "Layers"; tests/layers/check_layers.py checks that no #include crosses the allowed direction):
#
#   scene, state            over kernels
#   dynamics, io            over scene and state
#   protocol                over dynamics and io
#   elastic                 over scene and state (CHOLMOD, Eigen)
#   analysis                over io (FFTW)
#   pictures                over elastic, io and render (OSMesa)
#
# Third-party libraries are linked PRIVATE where no header of the layer shows them, so that
# dynamics and protocol link without CHOLMOD, FFTW or OSMesa.
foreach(layer scene state dynamics io protocol elastic analysis pictures)
  add_subdirectory(${layer})
endforeach()

# Every layer, for the program and the tests.
add_library(cohdem_host INTERFACE)
target_link_libraries(cohdem_host INTERFACE cohdem_scene cohdem_state cohdem_dynamics cohdem_io cohdem_protocol
                      cohdem_elastic cohdem_analysis cohdem_pictures)
