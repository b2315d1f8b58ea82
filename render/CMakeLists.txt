# Offscreen renderer (OSMesa core profile, FreeType labels, libpng). It draws the picture
# description of picture.hpp and knows no type of the project: host/pictures/ turns states into
# pictures.
add_library(cohdem_render STATIC
  geometry.cpp
  gl_renderer.cpp
  text.cpp
  png_writer.cpp)
target_include_directories(cohdem_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cohdem_render PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype)
target_compile_options(cohdem_render PRIVATE ${COHDEM_WARNINGS})
