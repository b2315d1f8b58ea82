// Where a run file's states live, and how they are opened and edited: format 4 keeps each state
// in a file of its own reached by an external link, so that saving a state writes that state
// only; formats 2 and 3 kept every state inside the run file.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "host/io/run_file.hpp"
#include "host/io/file_seal.hpp"
#include "host/io/run_file_hdf5.hpp"
#include "host/io/safe_replace.hpp"

namespace cohdem::run_file_detail {

namespace fs = std::filesystem;

namespace {

// The oldest format whose results (moduli, analysis) are still stored into it.
constexpr int kOldestEditable = 3;

void check_index(const Io& io, int index, int count) {
  if (index < 0 || index >= count)
    throw std::out_of_range(
        io.path + ": state index " + std::to_string(index) + " out of range (" +
        (count == 0 ? std::string("the file holds no state") : "valid: 0 to " + std::to_string(count - 1)) + ")");
}

}  // namespace

Handle file_access(const Io& io) {
  Handle fapl = io.check(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "creating file properties");
  io.check(H5Pset_fclose_degree(fapl, H5F_CLOSE_SEMI), "creating file properties");
  return fapl;
}

std::string state_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%05d", index);
  return name;
}

std::string states_folder(const std::string& run_path) { return run_path + ".states"; }

std::string state_file(const std::string& run_path, int index) {
  return states_folder(run_path) + "/" + state_name(index) + ".h5";
}

Handle open_run(const Io& io, unsigned flags) {
  init_hdf5();
  // The bytes first: a seal that holds, or an older file that HDF5 has read once in a child
  // process, before this process parses any of it.
  const Seal seal = check_file(io.path, "run file");
  const htri_t is_hdf5 = H5Fis_hdf5(io.path.c_str());
  if (is_hdf5 == 0) unreadable(io.path, "not a cohdem run file (not an HDF5 file)");
  if (is_hdf5 < 0) unreadable(io.path, "cannot be read" + hdf5_detail());
  Handle fapl = file_access(io);
  const hid_t id = H5Fopen(io.path.c_str(), flags, fapl);
  if (id < 0) io.corrupt("cannot open");
  Handle file(id, H5Fclose);
  if (H5Aexists(file, "format") <= 0 || read_string_attr(io, file, "format") != kRunFileFormat)
    unreadable(io.path, std::string("not a cohdem run file (no attribute format = \"") + kRunFileFormat + "\")");
  const int version = format_of(io, file);
  // An older file is read, never extended: its states would mean other things than the new ones.
  const bool writing = flags != H5F_ACC_RDONLY;
  const int oldest = writing ? kOldestEditable : RunFile::oldest_readable_version;
  if (version < oldest || version > RunFile::format_version)
    unreadable(io.path, "unsupported format_version " + std::to_string(version) + " (this build " +
                            (writing ? "stores results into files of formats " : "reads formats ") +
                            std::to_string(oldest) + " to " + std::to_string(RunFile::format_version) +
                            (version < oldest ? "; run the scene again into a new directory)" : ")"));
  if (version >= kFirstSealedFormat && seal == Seal::unsealed)
    unreadable(io.path, "damaged: a run file of format " + std::to_string(version) +
                            " begins with its seal, and this one has none");
  return file;
}

int format_of(const Io& io, hid_t file) { return read_attr<int>(io, file, "format_version"); }

int count_states(const Io& io, hid_t file) {
  Handle states = open_group(io, file, "states");
  H5G_info_t info;
  if (H5Gget_info(states, &info) < 0) io.corrupt("reading group /states");
  return int(info.nlinks);
}

Handle open_state(const Io& io, hid_t file, int index) {
  check_index(io, index, count_states(io, file));
  Handle states = open_group(io, file, "states");
  const std::string name = state_name(index);
  H5L_info_t link;
  if (H5Lget_info(states, name.c_str(), &link, H5P_DEFAULT) < 0) io.corrupt("missing group '" + name + "'");
  if (link.type != H5L_TYPE_EXTERNAL)  // formats 2 and 3: a group of the run file
    return io.check_read(H5Gopen2(states, name.c_str(), H5P_DEFAULT), H5Gclose, "opening group " + name);
  // Format 4 on: the state file that the link names, checked, then opened by this process itself
  // (not through the link, which HDF5 may resolve elsewhere), so HDF5 reads the file checked.
  const std::string target = linked_state_file(io, file, index);
  const std::string which = "state " + name + " (" + target + ")";
  Seal seal = Seal::unsealed;
  const std::string problem = file_problem(target, "state file", seal);
  if (problem == "no such file")
    // A run file copied or moved without its folder of states: say which file is missing.
    unreadable(io.path, "state " + name + " is stored in " + target +
                            ", which is missing (a run file is copied or moved together with its folder of states)");
  if (!problem.empty()) unreadable(io.path, which + ": " + problem);
  const int version = format_of(io, file);
  if (version >= kFirstSealedFormat && seal == Seal::unsealed)
    unreadable(io.path, which + ": damaged: it carries no seal (every state file of format " + std::to_string(version) +
                            " begins with one)");
  // Weak closing: the file stays open while its root group does, and closes with it.
  Handle fapl = io.check(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "creating file properties");
  io.check(H5Pset_fclose_degree(fapl, H5F_CLOSE_WEAK), "creating file properties");
  const hid_t state_file = H5Fopen(target.c_str(), H5F_ACC_RDONLY, fapl);
  if (state_file < 0) unreadable(io.path, which + " cannot be read" + hdf5_detail());
  const hid_t root = H5Gopen2(state_file, "/", H5P_DEFAULT);
  H5Fclose(state_file);
  if (root < 0) unreadable(io.path, which + " cannot be read" + hdf5_detail());
  Handle g(root, H5Gclose);
  if (version >= kFirstSealedFormat) {
    const std::string differs = identity_problem(Io{target}, g, read_identity(io, file), index);
    if (!differs.empty()) unreadable(io.path, which + " " + differs);
  }
  return g;
}

std::string linked_state_file(const Io& io, hid_t file, int index) {
  Handle states = open_group(io, file, "states");
  const std::string name = state_name(index);
  H5L_info_t link;
  if (H5Lget_info(states, name.c_str(), &link, H5P_DEFAULT) < 0 || link.type != H5L_TYPE_EXTERNAL)
    io.corrupt("state " + name + " is no link to a state file");
  std::vector<char> value(link.u.val_size);
  const char* target = nullptr;
  const char* object = nullptr;
  if (H5Lget_val(states, name.c_str(), value.data(), value.size(), H5P_DEFAULT) < 0 ||
      H5Lunpack_elink_val(value.data(), value.size(), nullptr, &target, &object) < 0 || !target)
    io.corrupt("reading the link of state " + name);
  // Every link this build writes is RUN.h5.states/NNNNN.h5, relative to the run file's folder: one
  // that leaves it (an absolute path, "..") names another run's file, or none.
  const fs::path where(target);
  std::vector<std::string> parts;
  for (const auto& part : where) parts.push_back(part.string());
  const std::string folder = parts.empty() ? std::string() : parts.front();
  const bool inside = !where.is_absolute() && parts.size() == 2 && folder.size() > 7 &&
                      folder.compare(folder.size() - 7, 7, ".states") == 0 && parts[1] != ".." && parts[1] != ".";
  if (!inside)
    unreadable(io.path, "state " + name + " links to " + std::string(target) +
                            ", outside the run's own folder (a state's link names RUN.h5.states/NNNNN.h5, beside "
                            "the run file)");
  return (fs::path(directory_of(io.path)) / where).string();
}

void edit_run(const std::string& path, const std::string& what, const std::vector<int>& states,
              const StateEdit& edit_state, const RootEdit& edit_root) {
  int format = 0;
  {
    const Io io{path};
    Handle file = open_run(io, H5F_ACC_RDONLY);  // a bad original is reported as such, not as a bad copy
    format = format_of(io, file);
    if (format < kOldestEditable)
      unreadable(path, what + ": format_version " + std::to_string(format) +
                           " is read, never written to (this build writes into files of formats " +
                           std::to_string(kOldestEditable) + " to " + std::to_string(RunFile::format_version) +
                           "; run the scene again into a new directory)");
    const int count = count_states(io, file);
    for (const int index : states) check_index(io, index, count);
  }
  const auto open_copy = [](const Io& io) {
    init_hdf5();
    const hid_t id = H5Fopen(io.path.c_str(), H5F_ACC_RDWR, file_access(io));
    if (id < 0) io.corrupt("cannot open");
    return Handle(id, H5Fclose);
  };
  // Format 5: each file edited is sealed again, after HDF5 closed it and before it is renamed.
  const bool sealed = format >= kFirstSealedFormat;
  const auto edit_file = [&](const std::string& target, const std::function<void(const Io&, hid_t)>& edit) {
    edit_copy_and_rename(target, [&](const std::string& tmp) {
      const Io io{tmp};
      Handle file = open_copy(io);
      edit(io, file);
      io.check(file.close(), "closing");
      if (sealed) seal_file(tmp);
    });
  };
  std::string at;  // the file being edited, for the message
  try {
    if (format < kFirstFormatWithStateFiles) {
      at = path;
      edit_file(path, [&](const Io& io, hid_t file) {
        for (const int index : states) edit_state(io, open_state(io, file, index), index);
        if (edit_root) edit_root(io, file);
      });
      return;
    }
    std::vector<std::string> targets;
    {
      // Every state checked (its bytes, its identity) before the first is written.
      const Io io{path};
      Handle file = open_run(io, H5F_ACC_RDONLY);
      for (const int index : states) {
        open_state(io, file, index);
        targets.push_back(linked_state_file(io, file, index));
      }
    }
    for (std::size_t k = 0; k < states.size(); ++k) {
      const int index = states[k];
      at = targets[k];
      edit_file(at, [&](const Io& io, hid_t file) { edit_state(io, file, index); });
    }
    at = path;
    if (edit_root) edit_file(path, edit_root);
  } catch (const std::exception& e) {
    const std::string message =
        what + " failed at " + at + ", which is unchanged" +
        (states.size() > 1 && format >= kFirstFormatWithStateFiles ? " (files before it hold their new results)" : "") +
        ": " + e.what();
    // A state file found damaged only now is still a damaged input; anything else, a failed write.
    if (dynamic_cast<const DamagedRunFile*>(&e)) unreadable(path, message);
    unwritable(path, message);
  }
}

}  // namespace cohdem::run_file_detail
