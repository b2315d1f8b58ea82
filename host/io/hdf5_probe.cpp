#include "host/io/hdf5_probe.hpp"

#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace cohdem::run_file_detail {

namespace {

// Past this, the child is taken to be lost in a damaged structure (the largest files of a run read
// in well under a second).
constexpr double kProbeSeconds = 60.0;
// Bounds on a walk that a damaged structure could make endless or huge.
constexpr int kMaxDepth = 16;
constexpr hsize_t kMaxValues = hsize_t(1) << 28;

void read_attributes(hid_t object) {
  H5O_info_t info;
  if (H5Oget_info2(object, &info, H5O_INFO_NUM_ATTRS) < 0) return;
  for (hsize_t k = 0; k < info.num_attrs; ++k) {
    const hid_t a = H5Aopen_by_idx(object, ".", H5_INDEX_CRT_ORDER, H5_ITER_NATIVE, k, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) continue;
    const hid_t type = H5Aget_type(a), space = H5Aget_space(a);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (type >= 0 && n > 0 && hsize_t(n) < kMaxValues) {
      if (H5Tis_variable_str(type) > 0) {
        std::vector<char*> strings(std::size_t(n), nullptr);
        if (H5Aread(a, type, strings.data()) >= 0)
          for (char* s : strings) H5free_memory(s);
      } else if (const size_t width = H5Tget_size(type); width > 0) {
        std::vector<char> values(std::size_t(n) * width);
        H5Aread(a, type, values.data());
      }
    }
    H5Sclose(space);
    H5Tclose(type);
    H5Aclose(a);
  }
}

void read_dataset(hid_t d) {
  const hid_t type = H5Dget_type(d), space = H5Dget_space(d);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  const size_t width = type >= 0 ? H5Tget_size(type) : 0;
  // As the readers do (run_file_hdf5.hpp, read_array): nothing claimed beyond what is stored.
  if (n > 0 && width > 0 && hsize_t(n) < kMaxValues && hsize_t(n) <= H5Dget_storage_size(d) / width &&
      H5Tget_class(type) != H5T_VLEN && H5Tis_variable_str(type) <= 0) {
    std::vector<char> values(std::size_t(n) * width);
    H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  }
  H5Sclose(space);
  H5Tclose(type);
  read_attributes(d);
}

// Every link of the group: external ones unpacked (not followed), hard ones opened and read.
void walk_group(hid_t group, int depth) {
  read_attributes(group);
  H5G_info_t info;
  if (depth > kMaxDepth || H5Gget_info(group, &info) < 0) return;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[256];
    if (H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT) <= 0) continue;
    H5L_info_t link;
    if (H5Lget_info(group, name, &link, H5P_DEFAULT) < 0) continue;
    if (link.type == H5L_TYPE_EXTERNAL) {
      std::vector<char> value(link.u.val_size);
      const char *file = nullptr, *object = nullptr;
      if (H5Lget_val(group, name, value.data(), value.size(), H5P_DEFAULT) >= 0)
        H5Lunpack_elink_val(value.data(), value.size(), nullptr, &file, &object);
      continue;
    }
    if (link.type != H5L_TYPE_HARD) continue;
    const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
    if (object < 0) continue;
    const H5I_type_t type = H5Iget_type(object);
    if (type == H5I_GROUP) walk_group(object, depth + 1);
    if (type == H5I_DATASET) read_dataset(object);
    H5Oclose(object);
  }
}

[[noreturn]] void probe_in_child(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file >= 0) {
    const hid_t root = H5Gopen2(file, "/", H5P_DEFAULT);
    if (root >= 0) {
      walk_group(root, 0);
      H5Gclose(root);
    }
  }
  // No handler, no buffer of the parent's runs on the way out; HDF5's errors are the reader's to
  // report, in the parent.
  _exit(0);
}

double now() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

std::string probe_hdf5_file(const std::string& path) {
  const pid_t child = ::fork();
  if (child < 0) return {};  // no child to spare: the file is read as before
  if (child == 0) probe_in_child(path);
  const double start = now();
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0) return {};
    if (now() - start > kProbeSeconds) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      return "damaged: HDF5 did not finish reading its structure within " + std::to_string(int(kProbeSeconds)) +
             " s (this file, written before format 5, has no checksum to say where)";
    }
    const timespec pause{0, 2'000'000};
    nanosleep(&pause, nullptr);
  }
  if (WIFSIGNALED(status))
    return "damaged: its HDF5 structure is corrupt (the HDF5 library fails reading it; this file, written before "
           "format 5, has no checksum to say where)";
  return {};
}

}  // namespace cohdem::run_file_detail
