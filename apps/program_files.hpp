#pragma once
// Where the program finds itself and the files it runs beside itself. Everything is found from
// the program's own path, never from where it was built: PREFIX/bin/cohdem finds its files in
// PREFIX/share/cohdem, where `cmake --install` puts them; the build tree has the same layout
// (BUILD/apps/cohdem, BUILD/share/cohdem linking the source tree's files, apps/CMakeLists.txt).
#include <string>

namespace cohdem::app {

// This program's own file (/proc/self/exe), `argv0` where the system does not say.
std::string this_program(const char* argv0);

// PROGRAM_DIR/../share/cohdem/NAME: a file installed with the program (the plot script).
std::string program_file(const std::string& name);

}  // namespace cohdem::app
