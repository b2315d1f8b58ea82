// What binds each state file to its run (format 5): the run's identity, the state's index and the
// checksum of its arrays, kept in the state file and, for the checksum, in the run file's table.
// A state file copied from another run, put in another state's place or holding other arrays is
// told apart by them (docs/FILE_FORMAT.md, "Seals and checksums").
#include <cstdint>
#include <string>
#include <vector>

#include "host/io/run_file_hdf5.hpp"
#include "host/io/sha256.hpp"

// The checksum is of the values' bytes as stored (little-endian), taken from memory.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the checksums of the run files assume a little-endian host");

namespace cohdem::run_file_detail {

namespace {

constexpr std::size_t kDigits = 64;  // hex digits of a SHA-256
constexpr hsize_t kTableChunk = 64;

Handle checksum_type(const Io& io) {
  Handle t = io.check(H5Tcopy(H5T_C_S1), H5Tclose, "creating a string type");
  io.check(H5Tset_size(t, kDigits), "creating a string type");
  io.check(H5Tset_strpad(t, H5T_STR_NULLPAD), "creating a string type");
  return t;
}

// One array into the digest: its name, its length (8 bytes, little-endian) and its bytes.
template <class T>
void add_array(Sha256& h, const std::string& name, const std::vector<T>& values) {
  h.update(name.c_str(), name.size() + 1);
  std::uint64_t n = values.size();
  unsigned char length[8];
  for (int b = 0; b < 8; ++b) length[b] = (unsigned char)(n >> (8 * b));
  h.update(length, sizeof length);
  h.update(values.data(), values.size() * sizeof(T));  // little-endian, as in the file
}

std::string first_part(const std::string& identity) { return identity.substr(0, identity.find(';')); }

}  // namespace

std::string identity_of(const std::string& scene_text, const std::string& sample) {
  const std::string scene = "scene sha256:" + sha256_hex(scene_text);
  return sample.empty() ? scene : "sample " + sample + "; " + scene;
}

std::string arrays_checksum(const SystemState& state, const std::vector<TimeSeriesRow>& rows) {
  Sha256 h;
  ParticleSnapshot::for_each_column(
      [&](const auto& column) { add_array(h, std::string("particles/") + column.name, state.particles.*column.values); });
  ContactSnapshot::for_each_column(
      [&](const auto& column) { add_array(h, std::string("contacts/") + column.name, state.contacts.*column.values); });
  std::vector<double> values(rows.size());
  for (const auto& [field, member] : kSeriesFields) {
    for (std::size_t k = 0; k < rows.size(); ++k) values[k] = rows[k].*member;
    add_array(h, std::string("timeseries/") + field, values);
  }
  return h.hex();
}

void create_checksum_table(const Io& io, hid_t file) {
  const hsize_t none = 0, unlimited = H5S_UNLIMITED;
  Handle s = io.check(H5Screate_simple(1, &none, &unlimited), H5Sclose, "creating a dataspace");
  Handle dcpl = io.check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "creating dataset properties");
  io.check(H5Pset_chunk(dcpl, 1, &kTableChunk), "creating dataset properties");
  Handle t = checksum_type(io);
  io.check(H5Dcreate2(file, kChecksumTable, t, s, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
           std::string("creating dataset ") + kChecksumTable);
}

void append_checksum(const Io& io, hid_t file, int index, const std::string& checksum) {
  Handle d = io.check(H5Dopen2(file, kChecksumTable, H5P_DEFAULT), H5Dclose,
                      std::string("opening dataset ") + kChecksumTable);
  const hsize_t size = hsize_t(index) + 1, at = hsize_t(index), one = 1;
  io.check(H5Dset_extent(d, &size), std::string("extending dataset ") + kChecksumTable);
  Handle file_space = io.check(H5Dget_space(d), H5Sclose, "selecting a row");
  io.check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &at, nullptr, &one, nullptr), "selecting a row");
  Handle memory = space(io, {1});
  Handle t = checksum_type(io);
  std::string row = checksum;
  row.resize(kDigits, '\0');
  io.check(H5Dwrite(d, t, memory, file_space, H5P_DEFAULT, row.data()),
           std::string("writing dataset ") + kChecksumTable);
}

void shorten_checksum_table(const Io& io, hid_t file, int count) {
  Handle d = io.check(H5Dopen2(file, kChecksumTable, H5P_DEFAULT), H5Dclose,
                      std::string("opening dataset ") + kChecksumTable);
  const hsize_t size = hsize_t(count);
  io.check(H5Dset_extent(d, &size), std::string("shortening dataset ") + kChecksumTable);
}

RunIdentity read_identity(const Io& io, hid_t file) {
  RunIdentity run;
  run.identity = read_string_attr(io, file, "identity");
  if (H5Lexists(file, kChecksumTable, H5P_DEFAULT) <= 0)
    io.corrupt(std::string("missing dataset '") + kChecksumTable + "'");
  Handle d = io.check_read(H5Dopen2(file, kChecksumTable, H5P_DEFAULT), H5Dclose,
                           std::string("opening dataset ") + kChecksumTable);
  const hsize_t n = length_of(io, d, kChecksumTable);
  Handle stored = io.check_read(H5Dget_type(d), H5Tclose, std::string("reading dataset ") + kChecksumTable);
  if (H5Tget_class(stored) != H5T_STRING || H5Tget_size(stored) != kDigits)
    io.corrupt(std::string("dataset '") + kChecksumTable + "' is not a table of checksums");
  std::vector<char> bytes(n * kDigits);
  Handle t = checksum_type(io);
  if (n > 0 && H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0)
    io.corrupt(std::string("reading dataset '") + kChecksumTable + "'");
  for (hsize_t k = 0; k < n; ++k) run.checksums.emplace_back(bytes.data() + k * kDigits, kDigits);
  if (const int states = count_states(io, file); int(n) != states)
    io.corrupt("its table of checksums has " + std::to_string(n) + " rows for " + std::to_string(states) + " states");
  return run;
}

void write_state_identity(const Io& io, hid_t state, const std::string& identity, int index,
                          const std::string& checksum) {
  write_attr(io, state, "identity", identity);
  write_attr(io, state, "index", &index);
  write_attr(io, state, "checksum", checksum);
}

std::string identity_problem(const Io& state_io, hid_t state, const RunIdentity& run, int index) {
  for (const char* name : {"identity", "index", "checksum"})
    if (H5Aexists(state, name) <= 0)
      return std::string("carries no ") + name + " (a state file of format 5 binds itself to its run by it)";
  const std::string identity = read_string_attr(state_io, state, "identity");
  if (identity != run.identity) {
    const bool same_scene = identity.substr(identity.find(';') + 1) == run.identity.substr(run.identity.find(';') + 1);
    return "belongs to another run: it carries the identity \"" + (same_scene ? first_part(identity) : identity) +
           "\", the run \"" + (same_scene ? first_part(run.identity) : run.identity) + "\"" +
           (same_scene ? " (the same scene)" : "");
  }
  const int own = read_attr<int>(state_io, state, "index");
  if (own != index)
    return "is state " + state_name(own) + " of this run (its index), in the place of state " + state_name(index);
  const std::string checksum = read_string_attr(state_io, state, "checksum");
  if (checksum != run.checksums[index])
    return "holds other arrays than the run saved as state " + state_name(index) + " (checksum " +
           checksum.substr(0, 12) + "..., the run file's table " + run.checksums[index].substr(0, 12) + "...)";
  return {};
}

}  // namespace cohdem::run_file_detail
