#pragma once
// A file without a seal (formats 2 to 4, file_seal.hpp) has nothing to check its bytes by, and HDF5
// 1.10 can crash on damaged metadata (a SIGSEGV in H5F__accum_read, from H5Gget_info). Such a file
// is first read whole by HDF5 in a child process: every group, link, attribute and dataset that a
// reader of this build opens. A child that dies or does not end names the file as damaged; the
// reader itself then goes on with a file that HDF5 has read once without harm.
#include <string>

namespace cohdem::run_file_detail {

// "" when a child process read the file at `path` to its end (or could not be started); else the
// problem, in words.
std::string probe_hdf5_file(const std::string& path);

}  // namespace cohdem::run_file_detail
