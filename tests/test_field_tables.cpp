// The field tables (kernels/disk_fields.hpp, kernels/pair_fields.hpp) drive every list of the
// fields: each test walks a table and checks that one list holds each of its columns, so that a
// list written beside the table, or one that misses a column, fails here.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "host/io/file_seal.hpp"
#include "host/io/run_file.hpp"
#include "host/state/finite_watchdog.hpp"
#include "kernels/contact_law.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/spatial_order.hpp"
#include "state_digest.hpp"

namespace cohdem {
namespace {

namespace fs = std::filesystem;

template <class C>
using ValueOf = typename std::decay_t<C>::value_type;

// Element k of the c-th column of a table: distinct across columns and elements, so that a value
// copied into the wrong column or to the wrong disk shows. Reals stay in (0, 1), as positions,
// sizes and masses must (state_checks.hpp); the only integer column tagged, a pair state, takes
// the valid bit sets.
template <class T>
T tag(int c, int k) {
  if constexpr (std::is_floating_point_v<T>) {
    return (T(1000 * (c + 1) + k) + T(0.25)) / T(1e6);
  } else {
    constexpr unsigned char kStates[] = {1, 2, 6, 10, 14};
    return T(kStates[(7 * c + k) % 5]);
  }
}

ParticleSnapshot tagged_disks(int n) {
  ParticleSnapshot p;
  p.resize(n);
  int c = 0;
  ParticleSnapshot::for_each_column([&](const auto& column) {
    for (int k = 0; k < n; ++k) (p.*column.values)[k] = tag<ValueOf<decltype(column)>>(c, k);
    ++c;
  });
  return p;
}

// The pairs (k, k + 1) of n disks, every other column tagged.
ContactSnapshot tagged_pairs(int n) {
  ContactSnapshot s;
  for (int k = 0; k + 1 < n; ++k) {
    s.i.push_back(k);
    s.j.push_back(k + 1);
  }
  int c = 0;
  ContactSnapshot::for_each_column([&](const auto& column) {
    if (!column.has(kKey)) {
      auto& values = s.*column.values;
      values.clear();
      for (int k = 0; k + 1 < n; ++k) values.push_back(tag<ValueOf<decltype(column)>>(c, k));
    }
    ++c;
  });
  return s;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template <class Snapshot>
void expect_same_columns(const Snapshot& got, const Snapshot& want) {
  Snapshot::for_each_column(
      [&](const auto& column) { EXPECT_TRUE(same_bits(got.*column.values, want.*column.values)) << column.name; });
}

template <class Snapshot>
std::vector<std::string> names_of() {
  std::vector<std::string> names;
  Snapshot::for_each_column([&](const auto& column) { names.push_back(column.name); });
  return names;
}

// The HDF5 type name the run file gives a column's values (docs/FILE_FORMAT.md).
template <class T>
std::string type_name() {
  if constexpr (std::is_same_v<T, double>) return "double";
  if constexpr (std::is_same_v<T, int>) return "int32";
  if constexpr (std::is_same_v<T, unsigned char>) return "uint8";
  return "unknown";
}

class FieldTables : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cohdem_field_tables_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A run file holding one state of `disks` tagged disks and their tagged pairs.
  std::string saved_state(const std::string& name, int disks) {
    const std::string path = (dir_ / name).string();
    RunFile::create(path, "");
    StateRecord r;
    r.state.particles = tagged_disks(disks);
    r.state.contacts = tagged_pairs(disks);
    r.label = "tagged";
    RunFile::append(path, r, {});
    return path;
  }

  fs::path dir_;
};

TEST_F(FieldTables, NamesAreUniqueAndUnitsGiven) {
  for (const auto& names : {names_of<ParticleSnapshot>(), names_of<ContactSnapshot>()}) {
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  }
  ParticleSnapshot::for_each_column([](const auto& column) { EXPECT_STRNE(column.unit, "") << column.name; });
  std::vector<std::string> keys;
  ContactSnapshot::for_each_column([&](const auto& column) {
    EXPECT_STRNE(column.unit, "") << column.name;
    if (column.has(kKey)) keys.push_back(column.name);
  });
  // copy_to_device and the neighbor list read the keys by these names.
  EXPECT_EQ(keys, (std::vector<std::string>{"i", "j"}));
}

TEST_F(FieldTables, AddedPairHasEveryColumn) {
  ContactSnapshot s = tagged_pairs(3);
  const int k = s.add_pair(4, 7, kSliding);
  ASSERT_EQ(k, 2);
  ContactSnapshot::for_each_column([&](const auto& column) {
    const auto& values = s.*column.values;
    ASSERT_EQ(int(values.size()), 3) << column.name;
    if (!column.has(kKey) && std::string(column.name) != "state") {
      EXPECT_EQ(values[k], 0) << column.name;
    }
  });
  EXPECT_EQ(s.i[k], 4);
  EXPECT_EQ(s.j[k], 7);
  EXPECT_EQ(s.state[k], kSliding);
}

TEST_F(FieldTables, DeviceCopiesCarryEveryColumn) {
  const ParticleSnapshot disks = tagged_disks(37);
  Particles particles;
  copy_to_device(disks, particles);
  expect_same_columns(copy_to_host(particles), disks);

  const ContactSnapshot pairs = tagged_pairs(37);
  Contacts contacts;
  copy_to_device(pairs, 37, contacts);
  expect_same_columns(copy_to_host(contacts), pairs);
}

TEST_F(FieldTables, DeviceCopiesRefuseAColumnOfAnotherLength) {
  ParticleSnapshot disks = tagged_disks(5);
  disks.torque.pop_back();
  Particles particles;
  EXPECT_THROW(copy_to_device(disks, particles), std::invalid_argument);
  ContactSnapshot pairs = tagged_pairs(5);
  pairs.rolling_moment.pop_back();
  Contacts contacts;
  EXPECT_THROW(copy_to_device(pairs, 5, contacts), std::invalid_argument);
}

TEST_F(FieldTables, SpatialOrderPermutesEveryColumn) {
  const int n = 50;
  const ParticleSnapshot p = tagged_disks(n);
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = (17 * k + 3) % n;  // 17 is prime to 50: a permutation
  const ParticleSnapshot q = reordered(p, order);
  ParticleSnapshot::for_each_column([&](const auto& column) {
    const auto &from = p.*column.values, &to = q.*column.values;
    ASSERT_EQ(to.size(), from.size()) << column.name;
    for (int k = 0; k < n; ++k) EXPECT_EQ(to[k], from[order[k]]) << column.name << "[" << k << "]";
  });
}

TEST_F(FieldTables, RunFileHoldsEachColumnAsADatasetAndReadsItBack) {
  const std::string path = saved_state("run.h5", 23);
  const StateRecord back = RunFile::read_state(path, 0);
  expect_same_columns(back.state.particles, tagged_disks(23));
  expect_same_columns(back.state.contacts, tagged_pairs(23));

  // No dataset beside the columns, and each of the column's type.
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  auto datasets_of = [&](const char* group) {
    std::set<std::string> names;
    const hid_t g = H5Gopen2(file, group, H5P_DEFAULT);
    H5Literate(
        g, H5_INDEX_NAME, H5_ITER_INC, nullptr,
        [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
          static_cast<std::set<std::string>*>(out)->insert(name);
          return 0;
        },
        &names);
    H5Gclose(g);
    return names;
  };
  auto expect_datasets = [&](const auto& names, const char* group) {
    EXPECT_EQ(datasets_of(group), std::set<std::string>(names.begin(), names.end())) << group;
  };
  expect_datasets(names_of<ParticleSnapshot>(), "/states/00000/particles");
  expect_datasets(names_of<ContactSnapshot>(), "/states/00000/contacts");
  auto expect_type = [&](const std::string& group, const auto& column) {
    using T = ValueOf<decltype(column)>;
    const hid_t d = H5Dopen2(file, (group + "/" + column.name).c_str(), H5P_DEFAULT);
    ASSERT_GE(d, 0) << column.name;
    const hid_t t = H5Dget_type(d);
    EXPECT_EQ(H5Tget_class(t), std::is_floating_point_v<T> ? H5T_FLOAT : H5T_INTEGER) << column.name;
    EXPECT_EQ(H5Tget_size(t), sizeof(T)) << column.name;
    H5Tclose(t);
    H5Dclose(d);
  };
  ParticleSnapshot::for_each_column([&](const auto& column) { expect_type("/states/00000/particles", column); });
  ContactSnapshot::for_each_column([&](const auto& column) { expect_type("/states/00000/contacts", column); });
  H5Fclose(file);
}

TEST_F(FieldTables, ReadingAStateNeedsEveryColumn) {
  const std::string original = saved_state("run.h5", 6);
  auto expect_needed = [&](const std::string& group, const std::string& name) {
    // A copy of the run file and its states, in a folder of its own (the links are relative).
    const fs::path folder = dir_ / ("without_" + name);
    fs::create_directory(folder);
    const std::string path = (folder / "run.h5").string();
    fs::copy_file(original, path);
    fs::copy(original + ".states", path + ".states", fs::copy_options::recursive);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    ASSERT_GE(H5Ldelete(file, (group + "/" + name).c_str(), H5P_DEFAULT), 0) << name;
    H5Fclose(file);
    // Sealed again: the seal would refuse any edit; this one is for the reader's own checks.
    run_file_detail::seal_file(path + ".states/00000.h5");
    try {
      RunFile::read_state(path, 0);
      ADD_FAILURE() << "read without dataset " << name;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("missing dataset '" + name + "'"), std::string::npos) << e.what();
    }
  };
  for (const std::string& name : names_of<ParticleSnapshot>()) expect_needed("/states/00000/particles", name);
  for (const std::string& name : names_of<ContactSnapshot>()) expect_needed("/states/00000/contacts", name);
}

TEST_F(FieldTables, DigestCoversExactlyTheEvolvingColumns) {
  const ParticleSnapshot base = tagged_disks(5);
  const std::uint64_t h = test::digest(base);
  int evolving = 0;
  ParticleSnapshot::for_each_column([&](const auto& column) {
    ParticleSnapshot changed = base;
    (changed.*column.values)[2] += 1;
    if (column.has(kEvolving)) {
      ++evolving;
      EXPECT_NE(test::digest(changed), h) << column.name << " is not in the digest";
    } else {
      EXPECT_EQ(test::digest(changed), h) << column.name << " never changes, yet is in the digest";
    }
  });
  EXPECT_GT(evolving, 0);
}

TEST_F(FieldTables, WatchdogChecksEveryFloatingPointColumn) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SystemState clean;
  clean.particles = tagged_disks(4);
  clean.contacts = tagged_pairs(4);
  ASSERT_EQ(first_non_finite(clean), "");
  ParticleSnapshot::for_each_column([&](const auto& column) {
    if constexpr (std::is_floating_point_v<ValueOf<decltype(column)>>) {
      SystemState s = clean;
      (s.particles.*column.values)[1] = nan;
      EXPECT_EQ(first_non_finite(s), std::string("particles.") + column.name + "[1] = nan");

      // A step's failure names the evolving values of the disk at fault (the others never change).
      Particles particles;
      copy_to_device(s.particles, particles);
      StepTotals totals;
      totals.kinetic_translation = nan;
      const double stress[2][2] = {{0, 0}, {0, 0}};
      try {
        check_finite_step(7, totals, CellState{}, stress, particles);
        ADD_FAILURE() << "no failure";
      } catch (const NumericalFailure& e) {
        const std::string named = std::string(column.name) + " = nan";
        EXPECT_EQ(std::string(e.what()).find(named) != std::string::npos, column.has(kEvolving))
            << column.name << ": " << e.what();
      }
    }
  });
  ContactSnapshot::for_each_column([&](const auto& column) {
    if constexpr (std::is_floating_point_v<ValueOf<decltype(column)>>) {
      SystemState s = clean;
      (s.contacts.*column.values)[1] = nan;
      EXPECT_EQ(first_non_finite(s), std::string("contacts.") + column.name + "[1] = nan");
    }
  });
}

TEST_F(FieldTables, RebuildCarriesEveryHistoryColumn) {
  // A chain of four touching disks in a large cell: the list holds exactly the pairs (k, k + 1).
  const int n = 4;
  const double side = 20.0;
  ParticleSnapshot disks;
  disks.resize(n);
  for (int k = 0; k < n; ++k) {
    disks.sx[k] = (1.0 + 0.99 * k) / side;
    disks.sy[k] = 0.5;
    disks.diameter[k] = disks.mass[k] = 1.0;
    disks.inertia[k] = 0.125;
  }
  Particles particles;
  copy_to_device(disks, particles);
  PeriodicCell cell;
  cell.length[0] = cell.length[1] = side;
  const ContactSnapshot before = tagged_pairs(n);
  Contacts previous, now;
  copy_to_device(before, n, previous);
  NeighborList list(NeighborSettings{0.0, 0.1, 1.0});
  list.build(particles, cell, previous, now);
  const ContactSnapshot after = copy_to_host(now);
  ASSERT_EQ(after.size(), before.size());
  int history = 0;
  ContactSnapshot::for_each_column([&](const auto& column) {
    const auto &got = after.*column.values, &was = before.*column.values;
    if (column.has(kKey) || column.has(kHistory)) {
      history += column.has(kHistory);
      EXPECT_TRUE(same_bits(got, was)) << column.name << " not carried";
    } else {
      for (const auto x : got) EXPECT_EQ(x, ValueOf<decltype(column)>(0)) << column.name << " carried";
    }
  });
  EXPECT_GT(history, 0);

  // Without a previous list nothing is carried: every state is zero, so no pair interacts.
  Contacts fresh;
  list.build(particles, cell, Contacts{}, fresh);
  EXPECT_EQ(fresh.size(), before.size());
  EXPECT_EQ(copy_to_host(fresh).size(), 0);
}

// docs/FILE_FORMAT.md lists the datasets of a state in the tables' order, and gives each its
// type and unit.
TEST_F(FieldTables, FileFormatDocumentsEveryColumn) {
  std::ifstream in(std::string(COHDEM_SOURCE_DIR) + "/docs/FILE_FORMAT.md");
  ASSERT_TRUE(in) << "docs/FILE_FORMAT.md";
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);

  auto layout = [&](const std::string& group) {
    std::vector<std::string> names;
    for (const std::string& line : lines) {
      if (line.rfind(group, 0) != 0) continue;
      std::istringstream words(line.substr(group.size()));
      for (std::string w; words >> w;) names.push_back(w);
    }
    return names;
  };
  EXPECT_EQ(layout("/particles/"), names_of<ParticleSnapshot>());  // in a state file
  EXPECT_EQ(layout("/contacts/"), names_of<ContactSnapshot>());

  // The row of `name` in the table that follows the paragraph starting with `section`: its cells.
  auto row_of = [&](const std::string& section, const std::string& name) {
    auto line =
        std::find_if(lines.begin(), lines.end(), [&](const std::string& l) { return l.rfind(section, 0) == 0; });
    while (line != lines.end() && line->rfind("|", 0) != 0) ++line;
    for (; line != lines.end() && line->rfind("|", 0) == 0; ++line) {
      std::vector<std::string> cells;
      std::istringstream row(*line);
      for (std::string cell; std::getline(row, cell, '|');) {
        cell.erase(0, cell.find_first_not_of(' '));
        cell.erase(cell.find_last_not_of(' ') + 1);
        cells.push_back(cell);
      }
      if (cells.size() > 3 && cells[1].find("`" + name + "`") != std::string::npos) return cells;
    }
    return std::vector<std::string>{};
  };
  auto expect_documented = [&](const std::string& section, const auto& column) {
    const std::vector<std::string> cells = row_of(section, column.name);
    ASSERT_GT(cells.size(), 3u) << column.name << " has no row under " << section;
    EXPECT_EQ(cells[2], type_name<ValueOf<decltype(column)>>()) << column.name;
    EXPECT_EQ(cells[3], column.unit) << column.name;
  };
  ParticleSnapshot::for_each_column([&](const auto& column) { expect_documented("`particles/`", column); });
  ContactSnapshot::for_each_column([&](const auto& column) { expect_documented("`contacts/`", column); });
}

}  // namespace
}  // namespace cohdem
