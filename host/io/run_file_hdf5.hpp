#pragma once
// HDF5 C API helpers of the files io/ writes (run file, campaign summary) and of the analysis
// records analysis/ stores in the run file: an RAII handle, error context,
// typed attributes and 1D datasets. Every failure becomes an exception naming the file: a
// DamagedRunFile where a file is read, an OutputError where one is written (file_errors.hpp).
#include <hdf5.h>

#include <cstdlib>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "host/io/file_errors.hpp"
#include "host/io/run_file.hpp"
#include "host/state/moduli_result.hpp"

namespace cohdem::run_file_detail {

// A file that cannot be written (a full disk, a folder without permission): a failure of the
// system, not of the input.
[[noreturn]] inline void unwritable(const std::string& path, const std::string& what) {
  throw OutputError(path + ": " + what);
}

// A file that cannot be read as a run file (missing, foreign, damaged): bad input, not a failure
// of the program.
[[noreturn]] inline void unreadable(const std::string& path, const std::string& what) {
  throw DamagedRunFile(path + ": " + what);
}

// HDF5's own printing is off: its message reaches the user through our exception instead.
// HDF5's exit handler is off too: it closes again every file whose close failed (a full disk)
// and crashed doing so; every file is closed explicitly, and a file that failed is discarded.
inline void init_hdf5() {
  static const bool once = [] {
    H5dont_atexit();
    H5open();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

// What HDF5's error stack says, in the user's words: its file driver records the system's errno
// of a failed read or write, told as the system tells it (": No space left on device"); a file
// shorter than its own end of data is told as truncated. HDF5's own texts (buffer addresses, byte
// counts, function names) never reach a message. "" when the stack holds neither.
inline std::string hdf5_detail() {
  struct Found {
    int err = 0;
    bool truncated = false;
  } found;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        auto& f = *static_cast<Found*>(out);
        if (!e->desc) return 0;
        if (const char* at = std::strstr(e->desc, "errno = "); at && f.err == 0) f.err = std::atoi(at + 8);
        if (std::strstr(e->desc, "truncated file")) f.truncated = true;
        return 0;
      },
      &found);
  if (found.err > 0) return ": " + reason_of(found.err);
  return found.truncated ? " (the file is truncated)" : "";
}

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), closer_(o.closer_) {}
  Handle& operator=(Handle&&) = delete;
  ~Handle() { close(); }
  operator hid_t() const { return id_; }
  // Explicit close whose result matters (the file, before it is fsynced).
  herr_t close() { return id_ >= 0 ? closer_(std::exchange(id_, H5I_INVALID_HID)) : 0; }

 private:
  hid_t id_;
  Closer closer_;
};

// Error context: every failure names the file and what was being done. `check` guards a step
// that writes (or sets up a write), `check_read` one that reads what the file should hold.
struct Io {
  std::string path;

  Handle check(hid_t id, Handle::Closer closer, const std::string& what) const {
    if (id < 0) unwritable(path, what + hdf5_detail());
    return Handle(id, closer);
  }
  void check(herr_t rc, const std::string& what) const {
    if (rc < 0) unwritable(path, what + hdf5_detail());
  }
  // An object the file lists but HDF5 cannot open is damaged, as a missing one is.
  Handle check_read(hid_t id, Handle::Closer closer, const std::string& what) const {
    if (id < 0) corrupt(what);
    return Handle(id, closer);
  }
  [[noreturn]] void corrupt(const std::string& what) const {
    unreadable(path, "truncated or corrupt HDF5 file: " + what + hdf5_detail());
  }
};

template <class T>
struct Types;
template <>
struct Types<double> {
  static hid_t file() { return H5T_IEEE_F64LE; }
  static hid_t mem() { return H5T_NATIVE_DOUBLE; }
};
template <>
struct Types<int> {
  static hid_t file() { return H5T_STD_I32LE; }
  static hid_t mem() { return H5T_NATIVE_INT; }
};
template <>
struct Types<long long> {
  static hid_t file() { return H5T_STD_I64LE; }
  static hid_t mem() { return H5T_NATIVE_LLONG; }
};
template <>
struct Types<unsigned char> {
  static hid_t file() { return H5T_STD_U8LE; }
  static hid_t mem() { return H5T_NATIVE_UCHAR; }
};

inline Handle space(const Io& io, const std::vector<hsize_t>& dims) {
  if (dims.empty()) return io.check(H5Screate(H5S_SCALAR), H5Sclose, "creating a dataspace");
  return io.check(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose, "creating a dataspace");
}

inline Handle string_type(const Io& io) {
  Handle t = io.check(H5Tcopy(H5T_C_S1), H5Tclose, "creating a string type");
  io.check(H5Tset_size(t, H5T_VARIABLE), "creating a string type");
  io.check(H5Tset_cset(t, H5T_CSET_UTF8), "creating a string type");
  return t;
}

inline Handle open_group(const Io& io, hid_t parent, const std::string& name) {
  if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) <= 0) io.corrupt("missing group '" + name + "'");
  return io.check_read(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, "opening group " + name);
}

inline Handle create_group(const Io& io, hid_t parent, const std::string& name) {
  return io.check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                  "creating group " + name);
}

// --- attributes -------------------------------------------------------------------------

template <class T>
void write_attr(const Io& io, hid_t obj, const char* name, const T* data, const std::vector<hsize_t>& dims = {}) {
  Handle s = space(io, dims);
  Handle a = io.check(H5Acreate2(obj, name, Types<T>::file(), s, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                      std::string("creating attribute ") + name);
  io.check(H5Awrite(a, Types<T>::mem(), data), std::string("writing attribute ") + name);
}

inline void write_attr(const Io& io, hid_t obj, const char* name, const std::string& value) {
  Handle t = string_type(io), s = space(io, {});
  Handle a = io.check(H5Acreate2(obj, name, t, s, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                      std::string("creating attribute ") + name);
  const char* p = value.c_str();
  io.check(H5Awrite(a, t, &p), std::string("writing attribute ") + name);
}

inline Handle open_attr(const Io& io, hid_t obj, const char* name, hssize_t count) {
  if (H5Aexists(obj, name) <= 0) io.corrupt(std::string("missing attribute '") + name + "'");
  Handle a = io.check_read(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, std::string("opening attribute ") + name);
  Handle s = io.check_read(H5Aget_space(a), H5Sclose, std::string("reading attribute ") + name);
  if (H5Sget_simple_extent_npoints(s) != count) io.corrupt(std::string("attribute '") + name + "' has the wrong size");
  return a;
}

template <class T>
void read_attr(const Io& io, hid_t obj, const char* name, T* out, hssize_t count = 1) {
  Handle a = open_attr(io, obj, name, count);
  if (H5Aread(a, Types<T>::mem(), out) < 0) io.corrupt(std::string("reading attribute ") + name);
}

template <class T>
T read_attr(const Io& io, hid_t obj, const char* name) {
  T value{};
  read_attr(io, obj, name, &value);
  return value;
}

inline std::string read_string_attr(const Io& io, hid_t obj, const char* name) {
  Handle a = open_attr(io, obj, name, 1);
  Handle ft = io.check_read(H5Aget_type(a), H5Tclose, std::string("reading attribute ") + name);
  if (H5Tget_class(ft) != H5T_STRING) io.corrupt(std::string("attribute '") + name + "' is not a string");
  if (H5Tis_variable_str(ft) > 0) {
    Handle t = string_type(io);
    char* p = nullptr;
    if (H5Aread(a, t, &p) < 0) io.corrupt(std::string("reading attribute ") + name);
    std::string value = p ? p : "";
    H5free_memory(p);
    return value;
  }
  // Fixed-length strings too, in case another tool rewrote the file.
  std::string value(H5Tget_size(ft), '\0');
  Handle t = io.check_read(H5Tcopy(ft), H5Tclose, "copying a string type");
  if (H5Aread(a, t, value.data()) < 0) io.corrupt(std::string("reading attribute ") + name);
  return value.substr(0, value.find('\0'));
}

// --- datasets -----------------------------------------------------------------------------

template <class T>
void write_array(const Io& io, hid_t group, const char* name, const std::vector<T>& v) {
  Handle s = space(io, {hsize_t(v.size())});
  Handle d = io.check(H5Dcreate2(group, name, Types<T>::file(), s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
                      std::string("creating dataset ") + name);
  // Zero-length arrays are a valid empty dataset; HDF5 wants no buffer for them.
  if (!v.empty())
    io.check(H5Dwrite(d, Types<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
             std::string("writing dataset ") + name);
}

inline hsize_t length_of(const Io& io, hid_t dataset, const std::string& name) {
  Handle s = io.check_read(H5Dget_space(dataset), H5Sclose, "reading dataset " + name);
  hsize_t n = 0;
  if (H5Sget_simple_extent_ndims(s) != 1 || H5Sget_simple_extent_dims(s, &n, nullptr) < 0)
    io.corrupt("dataset '" + name + "' is not one-dimensional");
  return n;
}

template <class T>
std::vector<T> read_array(const Io& io, hid_t group, const std::string& name) {
  if (H5Lexists(group, name.c_str(), H5P_DEFAULT) <= 0) io.corrupt("missing dataset '" + name + "'");
  Handle d = io.check_read(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, "opening dataset " + name);
  const hsize_t n = length_of(io, d, name);
  // A damaged dataspace can claim any length: the data must be in the file before it is read
  // (HDF5 would return fill values for storage never written).
  Handle type = io.check_read(H5Dget_type(d), H5Tclose, "reading dataset " + name);
  const hsize_t stored = H5Dget_storage_size(d), width = H5Tget_size(type);
  if (n > 0 && (width == 0 || n > stored / width))
    io.corrupt("dataset '" + name + "' claims " + std::to_string(n) + " values of " + std::to_string(width) +
               " bytes but holds " + std::to_string(stored) + " bytes");
  std::vector<T> v(n);
  if (!v.empty() && H5Dread(d, Types<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    io.corrupt("reading dataset '" + name + "'");
  return v;
}

// The fields of a time-series row, in the order of their datasets.
using SeriesField = double TimeSeriesRow::*;
inline constexpr std::pair<const char*, SeriesField> kSeriesFields[] = {{"time", &TimeSeriesRow::time},
                                                                        {"L1", &TimeSeriesRow::L1},
                                                                        {"L2", &TimeSeriesRow::L2},
                                                                        {"sigma1", &TimeSeriesRow::sigma1},
                                                                        {"sigma2", &TimeSeriesRow::sigma2},
                                                                        {"kinetic", &TimeSeriesRow::kinetic},
                                                                        {"max_force", &TimeSeriesRow::max_force},
                                                                        {"max_moment", &TimeSeriesRow::max_moment},
                                                                        {"z", &TimeSeriesRow::z}};

// --- shared by the parts of the run file (run_file*.cpp, analysis/run_file_analysis.cpp) ------

// The first format that keeps each state in a state file of its own (formats 2-3: groups of the
// run file, and one /timeseries for the run).
inline constexpr int kFirstFormatWithStateFiles = 4;
// The root attribute `format` of every run file.
inline constexpr const char* kRunFileFormat = "cohdem-run";
// The run file's table of the states' checksums (format 5).
inline constexpr const char* kChecksumTable = "state_checksums";
// File access of every file written or read: SEMI, so that closing a file fails if an object is
// still open, instead of silently leaving it open (unflushed) until that object closes.
Handle file_access(const Io& io);
// "00042": the name of state 42's group under /states.
std::string state_name(int index);
// Format 4 keeps each state in a file of its own, PATH.states/NNNNN.h5, reached from the run file's
// /states/NNNNN by an external link (relative to the run file's folder).
std::string states_folder(const std::string& run_path);
std::string state_file(const std::string& run_path, int index);
// Opens `path` after checking that it is a cohdem run file this build reads (H5F_ACC_RDONLY) or
// edits (H5F_ACC_RDWR: formats 3 and 4; only format 4 is appended to).
Handle open_run(const Io& io, unsigned flags);
int format_of(const Io& io, hid_t file);
int count_states(const Io& io, hid_t file);
// The group of state `index` (in format 4, the root of its state file); throws std::out_of_range,
// with the valid range, on a bad index, and names the state file when it is missing.
Handle open_state(const Io& io, hid_t file, int index);
// The path of the file that the link of state `index` (format 4) names.
std::string linked_state_file(const Io& io, hid_t file, int index);
// Writes `moduli` as the moduli group of the state group `state` (replacing an earlier one).
void write_moduli_group(const Io& io, hid_t state, const ModuliResult& moduli);

// The first format whose files are sealed (file_seal.hpp) and whose states carry the run's
// identity, their index and the checksum of their arrays.
inline constexpr int kFirstSealedFormat = 5;

// What binds the state files to their run (format 5): the run file's `identity` and its table of
// the states' checksums, row k state k's (run_file_identity.cpp).
struct RunIdentity {
  std::string identity;
  std::vector<std::string> checksums;
};
// "sample type1_s1; scene sha256:<64 hex digits of the scene's text>" ("" sample: the scene only).
std::string identity_of(const std::string& scene_text, const std::string& sample);
// The SHA-256 of a state's arrays and of the time-series rows of its stage (docs/FILE_FORMAT.md).
std::string arrays_checksum(const SystemState& state, const std::vector<TimeSeriesRow>& rows);
void create_checksum_table(const Io& io, hid_t file);
void append_checksum(const Io& io, hid_t file, int index, const std::string& checksum);
// Keeps rows 0..count-1 of the table.
void shorten_checksum_table(const Io& io, hid_t file, int count);
// Throws DamagedRunFile unless the table has a row per state.
RunIdentity read_identity(const Io& io, hid_t file);
void write_state_identity(const Io& io, hid_t state, const std::string& identity, int index,
                          const std::string& checksum);
// "" when the state group carries the run's identity, its own index and the table's checksum;
// else what differs, in words.
std::string identity_problem(const Io& state_io, hid_t state, const RunIdentity& run, int index);

// Edits the groups of the given states, then (when given) the root of the run file, each file
// crash-safely (safe_replace.hpp): in format 4 each state's file is edited aside and renamed
// over it, then the run file; format 3 holds its states in the run file, rewritten once. A bad
// index throws std::out_of_range before anything is written; any other failure throws
// std::runtime_error naming `what` and the state at which it failed (the states before it keep
// their edit, each whole).
using StateEdit = std::function<void(const Io&, hid_t state, int index)>;
using RootEdit = std::function<void(const Io&, hid_t file)>;
void edit_run(const std::string& path, const std::string& what, const std::vector<int>& states,
              const StateEdit& edit_state, const RootEdit& edit_root = nullptr);

}  // namespace cohdem::run_file_detail
