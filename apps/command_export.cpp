// `cohdem export RUN.h5 --xdmf | --lammps-dump | --lammps-data [--state K] [--output FILE]`:
// a run file's states for the viewers and for LAMMPS (docs/EXPORT.md). Nothing of the run file
// changes; an existing output is replaced only with --force.
#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "exit_status.hpp"
#include "host/io/lammps_data_file.hpp"
#include "host/io/lammps_dump.hpp"
#include "host/io/run_file.hpp"
#include "host/io/xdmf_export.hpp"

namespace cohdem::app {
namespace {

struct ExportOptions {
  std::string file;
  bool xdmf = false;
  bool lammps_dump = false;
  bool lammps_data = false;
  int state = -1;  // --lammps-data: the last state when negative
  std::string output;
  bool force = false;
};

// RUN.h5 -> RUN + suffix, beside the run file.
std::string default_output(const std::string& run, const std::string& suffix) {
  std::filesystem::path p(run);
  if (p.extension() == ".h5") p.replace_extension();
  return p.string() + suffix;
}

// Throws BadInput for what the run file rules out; the rest is mapped by exit_status.hpp (an
// unreadable run file, an output that cannot be written).
int export_command(const ExportOptions& o) {
  const int states = RunFile::state_count(o.file);
  if (states == 0) throw BadInput(fmt::format("{}: the run file holds no state", o.file));
  int state = o.state;
  if (o.lammps_data) {
    if (state >= states)
      throw BadInput(fmt::format("{}: --state {} out of range (valid: 0 to {})", o.file, state, states - 1));
    if (state < 0) state = states - 1;
  }
  const std::string output = !o.output.empty() ? o.output
                             : o.xdmf          ? default_output(o.file, ".xdmf")
                             : o.lammps_dump   ? default_output(o.file, ".dump")
                                               : default_output(o.file, fmt::format("_{:05d}.data", state));
  std::error_code ec;
  if (std::filesystem::equivalent(output, o.file, ec))
    throw BadInput(fmt::format("{}: the output is the run file itself", output));
  if (!o.force && std::filesystem::exists(output))
    throw BadInput(fmt::format("{}: exists (--force replaces it)", output));
  if (o.xdmf) {
    write_xdmf(o.file, output);
    fmt::print("{}: {} state(s) of {} (open it with ParaView's XDMF Reader)\n", output, states, o.file);
  } else if (o.lammps_dump) {
    write_lammps_dump(o.file, output);
    fmt::print("{}: {} frame(s), one per state of {}\n", output, states, o.file);
  } else {
    const StateRecord r = RunFile::read_state(o.file, state);
    write_lammps_data(output, r.state,
                      fmt::format("LAMMPS data file: cohdem state {} ({}) of {}, time {:.17g}, 2D, atom_style sphere",
                                  state, r.label, o.file, r.state.time));
    fmt::print("{}: state {} ({}) of {}, {} disks\n", output, state, r.label, o.file, r.state.particles.size());
  }
  return kExitSuccess;
}

}  // namespace

Subcommand add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "a run file's states for ParaView (XDMF), OVITO and LAMMPS");
  cmd->add_option("file", o->file, "run file (HDF5), left unchanged")->required()->check(CLI::ExistingFile);
  CLI::Option* xdmf = cmd->add_flag("--xdmf", o->xdmf, "an XDMF file pointing into the run file (ParaView)");
  CLI::Option* dump = cmd->add_flag("--lammps-dump", o->lammps_dump, "a LAMMPS text dump, one frame per state (OVITO)");
  CLI::Option* data =
      cmd->add_flag("--lammps-data", o->lammps_data, "a LAMMPS data file of one state (atom_style sphere)");
  xdmf->excludes(dump)->excludes(data);
  dump->excludes(data);
  cmd->add_option("--state", o->state, "the state of --lammps-data (index; default: the last)")
      ->check(whole_index())
      ->needs(data);
  cmd->add_option("-o,--output", o->output,
                  "the file to write (default: beside the run file, RUN.xdmf, RUN.dump or RUN_NNNNN.data)")
      ->check(file_to_write());
  cmd->add_flag("--force", o->force, "replace an existing output");
  return {cmd, [o] {
            if (!o->xdmf && !o->lammps_dump && !o->lammps_data)
              throw BadInput("give one of --xdmf, --lammps-dump, --lammps-data");
            return export_command(*o);
          }};
}

}  // namespace cohdem::app
