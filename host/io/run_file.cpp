#include "host/io/run_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "host/io/run_file_hdf5.hpp"
#include "host/state/finite_watchdog.hpp"

namespace cohdem {

namespace fs = std::filesystem;
using namespace run_file_detail;

namespace {

using SeriesField = double TimeSeriesRow::*;
constexpr std::pair<const char*, SeriesField> kSeriesFields[] = {{"time", &TimeSeriesRow::time},
                                                                 {"L1", &TimeSeriesRow::L1},
                                                                 {"L2", &TimeSeriesRow::L2},
                                                                 {"sigma1", &TimeSeriesRow::sigma1},
                                                                 {"sigma2", &TimeSeriesRow::sigma2},
                                                                 {"kinetic", &TimeSeriesRow::kinetic},
                                                                 {"max_force", &TimeSeriesRow::max_force},
                                                                 {"max_moment", &TimeSeriesRow::max_moment},
                                                                 {"z", &TimeSeriesRow::z}};

using MeasureField = double EquilibriumMeasures::*;
constexpr std::pair<const char*, MeasureField> kMeasureFields[] = {
    {"max_static_force", &EquilibriumMeasures::max_force},
    {"max_static_moment", &EquilibriumMeasures::max_moment},
    {"stress_error", &EquilibriumMeasures::stress_error},
    {"kinetic_per_grain", &EquilibriumMeasures::kinetic_per_grain},
    {"max_dashpot_force", &EquilibriumMeasures::max_dashpot_force},
    {"max_dashpot_moment", &EquilibriumMeasures::max_dashpot_moment}};

constexpr const char* kFormat = "cohdem-run";
constexpr hsize_t kSeriesChunk = 1024;  // rows per chunk: 8 KiB, a few appends' worth

void require_equal(std::size_t n, std::size_t m, const std::string& what) {
  if (n != m)
    throw std::invalid_argument("RunFile::append: " + what + " arrays have unequal lengths (" + std::to_string(n) +
                                " and " + std::to_string(m) + ")");
}

// Every column of the snapshot has the length of the first.
template <class Snapshot>
void check_lengths(const Snapshot& s, const std::string& what) {
  std::size_t first = 0;
  bool is_first = true;
  Snapshot::for_each_column([&](const auto& column) {
    const std::size_t n = (s.*column.values).size();
    if (is_first) first = n;
    is_first = false;
    require_equal(first, n, what);
  });
}

void check_record(const StateRecord& r) {
  check_lengths(r.state.particles, "particle");
  check_lengths(r.state.contacts, "contact");
}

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

void write_state(const Io& io, hid_t file, const StateRecord& r) {
  Handle states = open_group(io, file, "states");
  const std::string name = state_name(count_states(io, file));
  Handle g = create_group(io, states, name);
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
  write_attr(io, g, "stress", &s.stress[0][0], {2, 2});
  // Only relaxations measure them; other states carry none (never a NaN in the file).
  if (std::isfinite(r.measures.max_force))
    for (const auto& [name, field] : kMeasureFields) write_attr(io, g, name, &(r.measures.*field));
  Handle particles = create_group(io, g, "particles");
  write_columns(io, particles, s.particles);
  Handle contacts = create_group(io, g, "contacts");
  write_columns(io, contacts, s.contacts);
}

void append_rows(const Io& io, hid_t file, const std::vector<TimeSeriesRow>& rows) {
  if (rows.empty()) return;
  Handle series = open_group(io, file, "timeseries");
  const hsize_t count = rows.size();
  std::vector<double> column(count);
  for (const auto& [field, member] : kSeriesFields) {
    Handle d =
        io.check(H5Dopen2(series, field, H5P_DEFAULT), H5Dclose, std::string("opening dataset timeseries/") + field);
    const hsize_t start = length_of(io, d, field), total = start + count;
    io.check(H5Dset_extent(d, &total), std::string("extending timeseries/") + field);
    Handle fspace = io.check(H5Dget_space(d), H5Sclose, "extending the time series");
    io.check(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, &start, nullptr, &count, nullptr), "selecting the new rows");
    Handle mspace = space(io, {count});
    for (hsize_t k = 0; k < count; ++k) column[k] = rows[k].*member;
    io.check(H5Dwrite(d, H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, column.data()),
             std::string("writing timeseries/") + field);
  }
}

// Durability of the data (a file) or of a rename (its directory).
void fsync_path(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), O_RDONLY | (directory ? O_DIRECTORY : 0));
  if (fd < 0) fail(path, std::string("cannot open for fsync: ") + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) fail(path, std::string("fsync failed: ") + std::strerror(err));
}

std::string directory_of(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? "." : dir.string();
}

// Writes the scene and the empty groups into a new file at `tmp`.
void write_new_file(const Io& io, const std::string& scene_text) {
  Handle fapl = io.check(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "creating file properties");
  io.check(H5Pset_fclose_degree(fapl, H5F_CLOSE_SEMI), "creating file properties");
  Handle file = io.check(H5Fcreate(io.path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose, "creating the file");
  const int version = RunFile::format_version;
  write_attr(io, file, "format", std::string(kFormat));
  write_attr(io, file, "format_version", &version);
  write_attr(io, file, "scene", scene_text);
  create_group(io, file, "states");
  Handle series = create_group(io, file, "timeseries");
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  Handle s = io.check(H5Screate_simple(1, &zero, &unlimited), H5Sclose, "creating a dataspace");
  Handle dcpl = io.check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "creating dataset properties");
  io.check(H5Pset_chunk(dcpl, 1, &kSeriesChunk), "creating dataset properties");
  for (const auto& field : kSeriesFields)
    io.check(H5Dcreate2(series, field.first, H5T_IEEE_F64LE, s, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
             std::string("creating timeseries/") + field.first);
  series.close();
  io.check(file.close(), "closing");
}

}  // namespace

namespace run_file_detail {

std::string state_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%05d", index);
  return name;
}

// Opens `path` after checking that it is an HDF5 file of this format and version.
Handle open_run(const Io& io, unsigned flags) {
  init_hdf5();
  std::error_code ec;
  const bool exists = fs::exists(io.path, ec);
  if (ec) fail(io.path, "cannot be read: " + ec.message());
  if (!exists) fail(io.path, "no such file");
  const htri_t is_hdf5 = H5Fis_hdf5(io.path.c_str());
  if (is_hdf5 == 0) fail(io.path, "not a cohdem run file (not an HDF5 file)");
  if (is_hdf5 < 0) fail(io.path, "cannot be read" + hdf5_detail());
  // SEMI: closing the file fails if an object is still open, instead of silently leaving the
  // file open (unflushed) until that object closes.
  Handle fapl = io.check(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "creating file properties");
  io.check(H5Pset_fclose_degree(fapl, H5F_CLOSE_SEMI), "creating file properties");
  const hid_t id = H5Fopen(io.path.c_str(), flags, fapl);
  if (id < 0) io.corrupt("cannot open");
  Handle file(id, H5Fclose);
  if (H5Aexists(file, "format") <= 0 || read_string_attr(io, file, "format") != kFormat)
    fail(io.path, std::string("not a cohdem run file (no attribute format = \"") + kFormat + "\")");
  const int version = read_attr<int>(io, file, "format_version");
  // An older file is read, never extended: its states would mean other things than the new ones.
  const bool writing = flags != H5F_ACC_RDONLY;
  const int oldest = writing ? RunFile::format_version : RunFile::oldest_readable_version;
  if (version < oldest || version > RunFile::format_version)
    fail(io.path,
         "unsupported format_version " + std::to_string(version) + " (this build " +
             (writing ? "extends files of format " + std::to_string(RunFile::format_version)
                      : "reads formats " + std::to_string(oldest) + " to " + std::to_string(RunFile::format_version)) +
             (version < oldest ? "; run the scene again into a new directory)" : ")"));
  return file;
}

int count_states(const Io& io, hid_t file) {
  Handle states = open_group(io, file, "states");
  H5G_info_t info;
  if (H5Gget_info(states, &info) < 0) io.corrupt("reading group /states");
  return int(info.nlinks);
}

Handle open_state(const Io& io, hid_t file, int index) {
  const int n = count_states(io, file);
  if (index < 0 || index >= n)
    throw std::out_of_range(io.path + ": state index " + std::to_string(index) + " out of range (" +
                            (n == 0 ? std::string("the file holds no state") : "valid: 0 to " + std::to_string(n - 1)) +
                            ")");
  Handle states = open_group(io, file, "states");
  return open_group(io, states, state_name(index));
}

void rewrite_safely(const std::string& path, const std::string& what,
                    const std::function<void(const Io&, hid_t)>& edit) {
  open_run(Io{path}, H5F_ACC_RDONLY);  // a bad original is reported as such, not as a bad copy
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  try {
    // A stale .tmp is the remains of an interrupted rewrite: overwrite it.
    fs::copy_file(path, tmp, fs::copy_options::overwrite_existing);
    const Io io{tmp};
    Handle file = open_run(io, H5F_ACC_RDWR);
    edit(io, file);
    io.check(file.close(), "closing");
    fsync_path(tmp, false);
    fs::rename(tmp, path);
  } catch (const std::out_of_range&) {
    fs::remove(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    fs::remove(tmp, ec);
    fail(path, what + " failed, file unchanged: " + e.what());
  }
  fsync_path(directory_of(path), true);
}

}  // namespace run_file_detail

void RunFile::create(const std::string& path, const std::string& scene_text) {
  init_hdf5();
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path, ec))) fail(path, "already exists (a run file is never overwritten)");
  // Built aside and linked into place, so a crash never leaves a half-written file at `path`.
  const std::string tmp = path + ".tmp";
  try {
    write_new_file(Io{tmp}, scene_text);
    fsync_path(tmp, false);
  } catch (const std::runtime_error& e) {
    fs::remove(tmp, ec);
    fail(path, std::string("cannot be written: ") + e.what());
  }
  // link() fails if `path` appeared meanwhile, where rename() would replace it. Filesystems
  // without hard links get the check-then-rename fallback.
  if (::link(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    const bool no_links = err == EPERM || err == ENOTSUP || err == EOPNOTSUPP || err == ENOSYS;
    if (!no_links || fs::exists(fs::symlink_status(path, ec))) {
      fs::remove(tmp, ec);
      if (err == EEXIST || no_links) fail(path, "already exists (a run file is never overwritten)");
      fail(path, std::string("cannot be written: ") + std::strerror(err));
    }
    fs::rename(tmp, path, ec);
    if (ec) {
      fs::remove(tmp, ec);
      fail(path, "cannot be written: " + ec.message());
    }
  }
  fs::remove(tmp, ec);  // the link's other name; gone already after the rename
  fsync_path(directory_of(path), true);
}

void RunFile::append(const std::string& path, const StateRecord& record, const std::vector<TimeSeriesRow>& rows,
                     const ModuliResult* moduli) {
  check_record(record);
  check_finite(record, rows);
  rewrite_safely(path, "append", [&](const Io& io, hid_t file) {
    const int index = count_states(io, file);
    write_state(io, file, record);
    append_rows(io, file, rows);
    if (moduli) write_moduli_group(io, open_state(io, file, index), *moduli);
  });
}

int RunFile::state_count(const std::string& path) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  return count_states(io, file);
}

namespace {

// The attributes of a state group: everything of its record but the arrays.
void read_record_attributes(const Io& io, hid_t g, StateRecord& r) {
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
  read_attr(io, g, "stress", &s.stress[0][0], 4);
  for (const auto& [name, field] : kMeasureFields)
    if (H5Aexists(g, name) > 0) r.measures.*field = read_attr<double>(io, g, name);
}

}  // namespace

StateRecord RunFile::read_state(const std::string& path, int index) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  Handle g = open_state(io, file, index);
  const std::string name = state_name(index);
  StateRecord r;
  read_record_attributes(io, g, r);
  SystemState& s = r.state;

  s.particles = read_columns<ParticleSnapshot>(io, open_group(io, g, "particles"), "state " + name + ": particle");
  s.contacts = read_columns<ContactSnapshot>(io, open_group(io, g, "contacts"), "state " + name + ": contact");
  return r;
}

std::vector<StateRecord> RunFile::read_records(const std::string& path) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  const int n = count_states(io, file);
  Handle states = open_group(io, file, "states");
  std::vector<StateRecord> out(n);
  for (int k = 0; k < n; ++k) {
    Handle g = open_group(io, states, state_name(k));
    read_record_attributes(io, g, out[k]);
  }
  return out;
}

std::vector<TimeSeriesRow> RunFile::read_timeseries(const std::string& path) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  Handle series = open_group(io, file, "timeseries");
  std::vector<TimeSeriesRow> rows;
  bool first = true;
  for (const auto& [field, member] : kSeriesFields) {
    const std::vector<double> column = read_array<double>(io, series, field);
    if (first) rows.resize(column.size());
    first = false;
    if (column.size() != rows.size()) io.corrupt("time-series columns of unequal lengths");
    for (std::size_t k = 0; k < column.size(); ++k) rows[k].*member = column[k];
  }
  return rows;
}

std::string RunFile::scene_text(const std::string& path) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  return read_string_attr(io, file, "scene");
}

}  // namespace cohdem
