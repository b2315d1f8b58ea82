# Offscreen renderer (OSMesa core profile, FreeType labels, libpng). The picture description and
# the renderer know nothing of the simulation; network_picture turns states into pictures.
add_library(cohdem_render STATIC
  geometry.cpp
  gl_renderer.cpp
  text.cpp
  png_writer.cpp
  network_picture.cpp)
target_include_directories(cohdem_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cohdem_render PUBLIC PkgConfig::OSMESA PNG::PNG Freetype::Freetype cohdem_kernels)
target_compile_options(cohdem_render PRIVATE ${COHDEM_WARNINGS})
