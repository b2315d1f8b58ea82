#pragma once
// Reading and checking the [path] table of a scene (scene.cpp calls it once the program is read).
#include "host/scene/table_reader.hpp"

namespace cohdem::scene_detail {

// `r` reads [path]; its values are checked against the program they follow. `unit` names the
// program's pressure key (P_star, P_over_KN or P) and `scale` converts it to absolute.
void read_path(const TableReader& r, const ProgramSpec& program, const std::string& unit, double scale,
               PathSpec& path);

}  // namespace cohdem::scene_detail
