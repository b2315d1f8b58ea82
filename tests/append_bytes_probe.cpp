// Bytes written by each RunFile::append as a run grows (docs/PERFORMANCE.md, "Run file appends"):
// appends `states` states of `disks` disks (1.5 contacts per disk) to a new run file and prints,
// per append, the bytes the process wrote to storage (/proc/self/io write_bytes, which counts the
// kernel's copy of a file too) and the size of the run file and of its newest state file.
//
// usage: append_bytes_probe FOLDER [disks] [states]
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

#include "host/io/run_file.hpp"

namespace {

namespace fs = std::filesystem;

long long written_bytes() {
  std::ifstream io("/proc/self/io");
  std::string key;
  long long value = 0;
  while (io >> key >> value)
    if (key == "write_bytes:") return value;
  return -1;
}

cohdem::StateRecord make_state(int disks, int index) {
  std::mt19937_64 rng(index);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  cohdem::StateRecord r;
  cohdem::ParticleSnapshot& p = r.state.particles;
  p.resize(disks);
  cohdem::ParticleSnapshot::for_each_column([&](const auto& column) {
    for (auto& x : p.*column.values) x = 0.5 + 0.49 * u(rng);  // in (0, 1): valid for every column
  });
  for (int k = 0; k + 1 < disks; ++k) {  // pairs (k, k+1), and (k, k+2) for every other k
    r.state.contacts.add_pair(k, k + 1, 2);
    if (k % 2 == 0 && k + 2 < disks) r.state.contacts.add_pair(k, k + 2, 2);
  }
  r.state.cell.length[0] = r.state.cell.length[1] = 100.0;
  r.state.time = index;
  r.state.step = index;
  r.label = "compression P*=" + std::to_string(index);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: append_bytes_probe FOLDER [disks] [states]\n";
    return 2;
  }
  const int disks = argc > 2 ? std::stoi(argv[2]) : 5000, states = argc > 3 ? std::stoi(argv[3]) : 40;
  const std::string path = (fs::path(argv[1]) / "probe.h5").string();
  cohdem::RunFile::create(path, "");
  std::vector<cohdem::TimeSeriesRow> rows(100);
  std::cout << "state written_bytes run_file_bytes state_file_bytes\n";
  for (int k = 0; k < states; ++k) {
    const cohdem::StateRecord r = make_state(disks, k);
    const long long before = written_bytes();
    cohdem::RunFile::append(path, r, rows);
    const long long after = written_bytes();
    const fs::path state_file =
        path + ".states/" + std::string(5 - std::to_string(k).size(), '0') + std::to_string(k) + ".h5";
    std::cout << k << ' ' << after - before << ' ' << fs::file_size(path) << ' '
              << (fs::exists(state_file) ? fs::file_size(state_file) : 0) << '\n';
  }
  return 0;
}
