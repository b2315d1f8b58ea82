#include "host/io/run_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "host/io/file_seal.hpp"
#include "host/io/run_file_hdf5.hpp"
#include "host/io/safe_replace.hpp"
#include "host/state/finite_watchdog.hpp"
#include "host/state/state_checks.hpp"

namespace cohdem {

namespace fs = std::filesystem;
using namespace run_file_detail;

namespace {

using MeasureField = double EquilibriumMeasures::*;
constexpr std::pair<const char*, MeasureField> kMeasureFields[] = {
    {"max_static_force", &EquilibriumMeasures::max_force},
    {"max_static_moment", &EquilibriumMeasures::max_moment},
    {"stress_error", &EquilibriumMeasures::stress_error},
    {"kinetic_per_grain", &EquilibriumMeasures::kinetic_per_grain},
    {"max_dashpot_force", &EquilibriumMeasures::max_dashpot_force},
    {"max_dashpot_moment", &EquilibriumMeasures::max_dashpot_moment}};

// One dataset per column of the snapshot (disk_fields.hpp, pair_fields.hpp), in the table's order.
template <class Snapshot>
void write_columns(const Io& io, hid_t group, const Snapshot& s) {
  Snapshot::for_each_column([&](const auto& column) { write_array(io, group, column.name, s.*column.values); });
}

// The snapshot from its datasets; `what` names the arrays in the error when their lengths differ.
template <class Snapshot>
Snapshot read_columns(const Io& io, hid_t group, const std::string& what) {
  Snapshot s;
  bool equal = true;
  std::size_t first = 0;
  bool is_first = true;
  Snapshot::for_each_column([&](const auto& column) {
    using T = typename std::decay_t<decltype(column)>::value_type;
    auto& values = s.*column.values;
    values = read_array<T>(io, group, column.name);
    if (is_first) first = values.size();
    is_first = false;
    equal = equal && values.size() == first;
  });
  if (!equal) io.corrupt(what + " arrays of unequal lengths");
  return s;
}

// Nothing non-finite is ever saved: a state or a time-series row holding a NaN or an infinity
// is the sign of a failed run (finite_watchdog.hpp), never a result.
void check_finite(const StateRecord& r, const std::vector<TimeSeriesRow>& rows) {
  std::string bad = first_non_finite(r.state);
  for (std::size_t k = 0; k < rows.size() && bad.empty(); ++k)
    for (const auto& [field, member] : kSeriesFields)
      if (!std::isfinite(rows[k].*member)) {
        bad = "timeseries." + std::string(field) + " = " + std::to_string(rows[k].*member);
        break;
      }
  if (!bad.empty())
    throw NumericalFailure("RunFile::append: state \"" + r.label + "\" refused, file unchanged: " + bad +
                           " is not finite");
}

// The state's attributes and arrays into the group `g` (the root of its state file).
void write_state(const Io& io, hid_t g, const StateRecord& r) {
  const SystemState& s = r.state;
  const int equilibrated = r.equilibrated;
  const int criteria[4] = {r.criteria.force, r.criteria.moment, r.criteria.stress, r.criteria.kinetic};
  write_attr(io, g, "label", r.label);
  write_attr(io, g, "time", &s.time);
  write_attr(io, g, "step", &s.step);
  write_attr(io, g, "pressure", &s.pressure);
  write_attr(io, g, "equilibrated", &equilibrated);
  write_attr(io, g, "criteria", criteria, {4});
  write_attr(io, g, "wall_seconds", &r.wall_seconds);
  write_attr(io, g, "stage", &r.stage);
  write_attr(io, g, "stage_time", &r.stage_time);
  const double summary[5] = {r.summary.phi, r.summary.z, r.summary.z_plus, r.summary.z_minus, r.summary.z_zero};
  write_attr(io, g, "summary", summary, {5});
  write_attr(io, g, "distant_pairs", &r.summary.distant);
  write_attr(io, g, "cell_length", s.cell.length, {2});
  write_attr(io, g, "cell_rate", s.cell.rate, {2});
  // A sheared cell's tilt and shear rate; a rectangular cell's files stay as they were.
  if (s.cell.tilt != 0.0 || s.cell.shear_rate != 0.0) {
    const double shear[2] = {s.cell.tilt, s.cell.shear_rate};
    write_attr(io, g, "cell_shear", shear, {2});
  }
  write_attr(io, g, "stress", &s.stress[0][0], {2, 2});
  // A [path] state's place on it; the program's states stay as they were.
  if (r.path.on_path) {
    const PathPoint& q = r.path;
    const double mask = (q.stress_controlled[0] ? 1 : 0) + (q.stress_controlled[1] ? 2 : 0) + (q.stress_controlled[2] ? 4 : 0);
    const double point[9] = {q.x, q.theta, q.p0, q.imposed[0], q.imposed[1], q.imposed[2], mask, q.strain,
                             q.failed ? 1.0 : 0.0};
    write_attr(io, g, "path_point", point, {9});
  }
  // Only relaxations measure them; other states carry none (never a NaN in the file).
  if (std::isfinite(r.measures.max_force))
    for (const auto& [name, field] : kMeasureFields) write_attr(io, g, name, &(r.measures.*field));
  Handle particles = create_group(io, g, "particles");
  write_columns(io, particles, s.particles);
  Handle contacts = create_group(io, g, "contacts");
  write_columns(io, contacts, s.contacts);
}

// The time-series rows of the stage the state closes: one contiguous dataset per field.
void write_rows(const Io& io, hid_t state, const std::vector<TimeSeriesRow>& rows) {
  Handle series = create_group(io, state, "timeseries");
  std::vector<double> column(rows.size());
  for (const auto& [field, member] : kSeriesFields) {
    for (std::size_t k = 0; k < rows.size(); ++k) column[k] = rows[k].*member;
    write_array(io, series, field, column);
  }
}

// The rows of `series`; `owner` names them in a message ("state 00001 (FILE)", "the time series").
std::vector<TimeSeriesRow> read_rows(const Io& io, hid_t series, const std::string& owner) {
  std::vector<TimeSeriesRow> rows;
  bool first = true;
  for (const auto& [field, member] : kSeriesFields) {
    const std::vector<double> column = read_array<double>(io, series, field);
    if (first) rows.resize(column.size());
    first = false;
    if (column.size() != rows.size())
      unreadable(io.path, owner + " is damaged: its time-series columns have unequal lengths (timeseries/" +
                              field + " " + std::to_string(column.size()) + ", timeseries/time " +
                              std::to_string(rows.size()) + ")");
    for (std::size_t k = 0; k < column.size(); ++k) {
      if (!std::isfinite(column[k]))
        unreadable(io.path, owner + " is damaged: timeseries/" + field + "[" + std::to_string(k) +
                                "] = " + std::to_string(column[k]) + " is not finite");
      rows[k].*member = column[k];
    }
  }
  return rows;
}

// "state 00001 (RUN.h5.states/00001.h5)" in format 4 on, "state 00001" before.
std::string state_owner(const Io& io, hid_t file, int index) {
  const std::string name = "state " + state_name(index);
  return format_of(io, file) >= kFirstFormatWithStateFiles ? name + " (" + linked_state_file(io, file, index) + ")"
                                                           : name;
}

// A new file with room for its seal (file_seal.hpp) before HDF5's first byte.
Handle create_file(const Io& io) {
  Handle fcpl = io.check(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "creating file properties");
  io.check(H5Pset_userblock(fcpl, kSealBytes), "creating file properties");
  return io.check(H5Fcreate(io.path.c_str(), H5F_ACC_TRUNC, fcpl, file_access(io)), H5Fclose, "creating the file");
}

// Writes the scene, the run's identity, the empty group of states and the empty table of their
// checksums into a new file at `io.path`, sealed.
void write_new_file(const Io& io, const std::string& scene_text, const std::string& identity) {
  Handle file = create_file(io);
  const int version = RunFile::format_version;
  write_attr(io, file, "format", std::string(kRunFileFormat));
  write_attr(io, file, "format_version", &version);
  write_attr(io, file, "scene", scene_text);
  write_attr(io, file, "identity", identity);
  create_group(io, file, "states");
  create_checksum_table(io, file);
  io.check(file.close(), "closing");
  seal_file(io.path);
}

// The folder of a run's state files, made if needed; never a symbolic link, through which the
// states of this run would be written into another's folder.
void prepare_states_folder(const std::string& run_path) {
  const std::string folder = states_folder(run_path);
  struct stat st;
  if (::lstat(folder.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode))
      unreadable(run_path, "its folder of states " + folder +
                               " is a symbolic link: a run's states are kept in a folder of its own, beside its run "
                               "file, never written through a link into another folder");
    if (!S_ISDIR(st.st_mode))
      unreadable(run_path, folder + " is not a folder (the run file keeps its states in it)");
    return;
  }
  if (errno != ENOENT) unwritable(folder, std::string("cannot be examined: ") + reason_of(errno));
  if (::mkdir(folder.c_str(), 0777) != 0) unwritable(folder, std::string("cannot be created: ") + reason_of(errno));
  fsync_path(directory_of(folder), true);
}

// The state file of state `index`, written aside and renamed into place (an orphan left by an
// interrupted append, never linked, is replaced), bound to its run and sealed.
void write_state_file(const std::string& run_path, int index, const StateRecord& record,
                      const std::vector<TimeSeriesRow>& rows, const ModuliResult* moduli, const std::string& identity,
                      const std::string& checksum) {
  write_aside_and_rename(state_file(run_path, index), [&](const std::string& tmp) {
    const Io io{tmp};
    Handle file = create_file(io);
    write_state(io, file, record);
    write_state_identity(io, file, identity, index, checksum);
    write_rows(io, file, rows);
    if (moduli) write_moduli_group(io, file, *moduli);
    io.check(file.close(), "closing");
    seal_file(tmp);
  });
}

// Adds /states/NNNNN to the run file at `io.path`: an external link, relative to the run file's
// folder, to the root of the state file of `run_path`.
void link_state(const Io& io, hid_t file, const std::string& run_path, int index) {
  Handle states = open_group(io, file, "states");
  const std::string name = state_name(index);
  const std::string target = fs::path(run_path).filename().string() + ".states/" + name + ".h5";
  io.check(H5Lcreate_external(target.c_str(), "/", states, name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
           "linking state " + name);
}

}  // namespace

void RunFile::create(const std::string& path, const std::string& scene_text, const std::string& sample) {
  init_hdf5();
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path, ec))) unwritable(path, "already exists (a run file is never overwritten)");
  // Built aside and linked into place, so a crash never leaves a half-written file at `path`.
  const std::string tmp = path + ".tmp";
  clear_temporary(tmp);
  try {
    write_new_file(Io{tmp}, scene_text, identity_of(scene_text, sample));
    fsync_path(tmp, false);
  } catch (const std::runtime_error& e) {
    fs::remove(tmp, ec);
    unwritable(path, std::string("cannot be written: ") + e.what());
  }
  // link() fails if `path` appeared meanwhile, where rename() would replace it. Filesystems
  // without hard links get the check-then-rename fallback.
  if (::link(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    const bool no_links = err == EPERM || err == ENOTSUP || err == EOPNOTSUPP || err == ENOSYS;
    if (!no_links || fs::exists(fs::symlink_status(path, ec))) {
      fs::remove(tmp, ec);
      if (err == EEXIST || no_links) unwritable(path, "already exists (a run file is never overwritten)");
      unwritable(path, std::string("cannot be written: ") + reason_of(err));
    }
    fs::rename(tmp, path, ec);
    if (ec) {
      fs::remove(tmp, ec);
      unwritable(path, "cannot be written: " + ec.message());
    }
  }
  fs::remove(tmp, ec);  // the link's other name; gone already after the rename
  fsync_path(directory_of(path), true);
}

void RunFile::append(const std::string& path, const StateRecord& record, const std::vector<TimeSeriesRow>& rows,
                     const ModuliResult* moduli) {
  check_finite(record, rows);
  // What a reader would refuse as damaged (unequal columns among it) is never written.
  if (const std::string problem = state_problem(record.state); !problem.empty())
    throw std::invalid_argument("RunFile::append: state \"" + record.label + "\" refused, file unchanged: " + problem);
  const Io io{path};
  int index = 0;
  std::string identity;
  {
    Handle file = open_run(io, H5F_ACC_RDONLY);
    const int version = format_of(io, file);
    if (version != format_version)
      // A file this build reads but never extends: damaged it is not, but no input to extend.
      unreadable(path, "format_version " + std::to_string(version) + " is read, never extended (this build appends to "
                           "format " + std::to_string(format_version) + ", whose states carry the checksums a resume "
                           "checks; run the scene again into a new directory)");
    index = count_states(io, file);
    identity = read_identity(io, file).identity;
  }
  // Every place the append writes through, checked before the first is written.
  for (const std::string& place : {state_file(path, index) + ".tmp", path + ".tmp"})
    if (const std::string problem = foreign_temporary(place); !problem.empty()) throw InputFileError(problem);
  const std::string checksum = arrays_checksum(record.state, rows);
  // The state's file first, then the link that makes it part of the run: a crash between the two
  // leaves an orphan state file that no reader sees and the next append replaces.
  try {
    prepare_states_folder(path);
    write_state_file(path, index, record, rows, moduli, identity, checksum);
    edit_copy_and_rename(path, [&](const std::string& tmp) {
      const Io copy{tmp};
      Handle file = open_run(copy, H5F_ACC_RDWR);
      link_state(copy, file, path, index);
      append_checksum(copy, file, index, checksum);
      copy.check(file.close(), "closing");
      seal_file(tmp);
    });
  } catch (const InputFileError&) {
    throw;  // something in the run's folder that is none of ours: named, nothing written
  } catch (const std::exception& e) {
    unwritable(path, std::string("append failed, file unchanged: ") + e.what());
  }
}

bool RunFile::present(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0 || errno != ENOENT;
}

int RunFile::state_count(const std::string& path) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  return count_states(io, file);
}

namespace {

// The first attribute of a record that no saved state can hold (every one is finite), or "".
// Called before the arrays are read: first_non_finite then checks the state's scalars only.
std::string record_problem(const StateRecord& r) {
  const SystemState& s = r.state;
  if (const std::string found = first_non_finite(s); !found.empty()) return found + " is not finite";
  const std::pair<const char*, double> finite[] = {{"stage_time", r.stage_time},
                                                   {"wall_seconds", r.wall_seconds},
                                                   {"summary[0] (Phi)", r.summary.phi},
                                                   {"summary[1] (z)", r.summary.z}};
  for (const auto& [name, value] : finite)
    if (!std::isfinite(value)) return name + std::string(" = ") + std::to_string(value) + " is not finite";
  for (int a = 0; a < 2; ++a)
    if (!(s.cell.length[a] > 0.0))
      return "cell_length[" + std::to_string(a) + "] = " + std::to_string(s.cell.length[a]) + " is not positive";
  if (s.step < 0) return "step = " + std::to_string(s.step) + " is negative";
  if (r.stage < -1) return "stage = " + std::to_string(r.stage) + " is below -1";
  if (r.path.on_path) {
    const PathPoint& q = r.path;
    const double values[] = {q.x, q.theta, q.p0, q.imposed[0], q.imposed[1], q.imposed[2], q.strain};
    for (double v : values)
      if (!std::isfinite(v)) return "path_point holds " + std::to_string(v) + ", not finite";
  }
  return {};
}

// The attributes of a state group: everything of its record but the arrays.
void read_record_attributes(const Io& io, hid_t g, int index, StateRecord& r) {
  SystemState& s = r.state;
  r.label = read_string_attr(io, g, "label");
  r.branch = branch_of_label(r.label);
  s.time = read_attr<double>(io, g, "time");
  s.step = read_attr<long long>(io, g, "step");
  s.pressure = read_attr<double>(io, g, "pressure");
  r.equilibrated = read_attr<int>(io, g, "equilibrated") != 0;
  int criteria[4];
  read_attr(io, g, "criteria", criteria, 4);
  r.criteria = {criteria[0] != 0, criteria[1] != 0, criteria[2] != 0, criteria[3] != 0};
  r.wall_seconds = read_attr<double>(io, g, "wall_seconds");
  r.stage = read_attr<int>(io, g, "stage");
  r.stage_time = read_attr<double>(io, g, "stage_time");
  double summary[5];
  read_attr(io, g, "summary", summary, 5);
  r.summary = {summary[0], summary[1], summary[2], summary[3], summary[4], read_attr<int>(io, g, "distant_pairs")};
  read_attr(io, g, "cell_length", s.cell.length, 2);
  read_attr(io, g, "cell_rate", s.cell.rate, 2);
  if (H5Aexists(g, "cell_shear") > 0) {
    double shear[2];
    read_attr(io, g, "cell_shear", shear, 2);
    s.cell.tilt = shear[0];
    s.cell.shear_rate = shear[1];
  }
  read_attr(io, g, "stress", &s.stress[0][0], 4);
  if (H5Aexists(g, "path_point") > 0) {
    double point[9];
    read_attr(io, g, "path_point", point, 9);
    PathPoint& q = r.path;
    q.on_path = true;
    q.x = point[0], q.theta = point[1], q.p0 = point[2];
    for (int c = 0; c < 3; ++c) q.imposed[c] = point[3 + c];
    const int mask = point[6] >= 0 && point[6] <= 7 && point[6] == std::floor(point[6]) ? int(point[6]) : -1;
    if (mask < 0) unreadable(io.path, "state " + state_name(index) + " is damaged: path_point holds a mask of " +
                                          std::to_string(point[6]) + ", not a whole number in [0, 7]");
    for (int c = 0; c < 3; ++c) q.stress_controlled[c] = (mask >> c) & 1;
    q.strain = point[7];
    q.failed = point[8] != 0;
  }
  for (const auto& [name, field] : kMeasureFields)
    if (H5Aexists(g, name) > 0) r.measures.*field = read_attr<double>(io, g, name);
  if (const std::string problem = record_problem(r); !problem.empty())
    unreadable(io.path, "state " + state_name(index) + " is damaged: " + problem);
}

}  // namespace

namespace {

// State `index` of the open run file, with every check a reader makes; in format 5 its time-series
// rows are read too (their checksum is taken with the arrays'), and handed to `rows` when given.
StateRecord read_checked_state(const Io& io, hid_t file, int index, std::vector<TimeSeriesRow>* rows) {
  Handle g = open_state(io, file, index);
  const std::string name = state_name(index);
  StateRecord r;
  read_record_attributes(io, g, index, r);
  SystemState& s = r.state;
  s.particles = read_columns<ParticleSnapshot>(io, open_group(io, g, "particles"), "state " + name + ": particle");
  s.contacts = read_columns<ContactSnapshot>(io, open_group(io, g, "contacts"), "state " + name + ": contact");
  // Nothing damaged reaches a simulation, an analysis or a picture.
  if (const std::string problem = state_problem(s); !problem.empty())
    unreadable(io.path, "state " + name + " is damaged: " + problem);
  // Format 5: the arrays read are those the checksum was taken of when the state was saved (the
  // seal already vouches for the file's bytes; this holds the arrays to them past HDF5 as well).
  if (format_of(io, file) >= kFirstSealedFormat) {
    std::vector<TimeSeriesRow> own = read_rows(io, open_group(io, g, "timeseries"), state_owner(io, file, index));
    if (arrays_checksum(s, own) != read_string_attr(io, g, "checksum"))
      unreadable(io.path, "state " + name + " (" + linked_state_file(io, file, index) +
                              ") is damaged: its arrays differ from those it was saved with (their SHA-256 checksum "
                              "does not match)");
    if (rows) *rows = std::move(own);
  }
  return r;
}

}  // namespace

StateRecord RunFile::read_state(const std::string& path, int index) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  return read_checked_state(io, file, index, nullptr);
}

int RunFile::format_version_of(const std::string& path) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  return format_of(io, file);
}

std::vector<StateRecord> RunFile::read_records(const std::string& path) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  const int n = count_states(io, file);
  std::vector<StateRecord> out(n);
  for (int k = 0; k < n; ++k) read_record_attributes(io, open_state(io, file, k), k, out[k]);
  return out;
}

std::vector<TimeSeriesRow> RunFile::read_timeseries(const std::string& path) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  if (format_of(io, file) < kFirstFormatWithStateFiles)
    return read_rows(io, open_group(io, file, "timeseries"), "the time series");
  // Format 4: each state holds the rows of its stage; the series is their concatenation.
  std::vector<TimeSeriesRow> rows;
  const int n = count_states(io, file);
  // Format 5: each state read whole, its arrays and rows checked against their checksum, as
  // every reader of rows or arrays does.
  const bool sealed = format_of(io, file) >= kFirstSealedFormat;
  for (int k = 0; k < n; ++k) {
    std::vector<TimeSeriesRow> more;
    if (sealed)
      read_checked_state(io, file, k, &more);
    else
      more = read_rows(io, open_group(io, open_state(io, file, k), "timeseries"), state_owner(io, file, k));
    rows.insert(rows.end(), more.begin(), more.end());
  }
  return rows;
}

std::string RunFile::scene_text(const std::string& path) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  return read_string_attr(io, file, "scene");
}

}  // namespace cohdem
