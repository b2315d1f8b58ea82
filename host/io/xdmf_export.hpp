#pragma once
// An XDMF 2 description of a run file's states for ParaView ("XDMF Reader"): the file only
// points into the run file's datasets (no array is copied), one time step per state, the disks
// as points and the interacting pairs as lines between them. Layout and limits: docs/EXPORT.md.
#include <string>

namespace cohdem {

// Writes the XDMF file at `xdmf_path` for the run file at `run_path` (read with RunFile: the
// state count, each state's time, cell lengths and array lengths). The run file is named in
// the XDMF by its path relative to the XDMF file's folder, so the two can be moved together.
// Throws DamagedRunFile when the run file cannot be read and OutputError (file_errors.hpp) when
// the XDMF file cannot be written, naming the path.
void write_xdmf(const std::string& run_path, const std::string& xdmf_path);

}  // namespace cohdem
