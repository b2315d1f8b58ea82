# Offscreen force-network renderer (OSMesa, libpng). Independent of the simulation classes.
add_library(cohdem_render INTERFACE)
target_link_libraries(cohdem_render INTERFACE PkgConfig::OSMESA PNG::PNG)
