#pragma once
// The seal of a run file or state file (format 5): its first 512 bytes, an HDF5 user block that the
// library skips, hold the file's length and the SHA-256 of every byte after them. A reader checks
// the seal before HDF5 parses a byte, because HDF5 1.10 does not check all the metadata it reads
// and can crash on a damaged file; a file that HDF5 wrote is sealed after it is closed, before it
// is fsynced and renamed into place (docs/FILE_FORMAT.md, "Seals and checksums").
//
// The header, ASCII, then zero bytes up to 512:
//     cohdem-seal 1\nsize <bytes of the whole file>\nsha256 <64 hex digits>\n
#include <hdf5.h>

#include <string>

namespace cohdem::run_file_detail {

// The user block every sealed file is created with (H5Pset_userblock).
inline constexpr hsize_t kSealBytes = 512;

enum class Seal { sealed, unsealed };

// Checks `path` before HDF5 reads it, opened without blocking: anything but a regular file (a
// FIFO, a device, a folder, a socket) is refused, as is a file this process may not read. Then: Seal::sealed when its seal holds; Seal::unsealed for a plain
// HDF5 file (formats 2 to 4, written before seals), which is first walked by HDF5 in a child
// process (hdf5_probe.hpp) so that a damaged one fails there, not here. Throws DamagedRunFile,
// naming the file and the problem in words (truncated, other bytes than sealed, a damaged header,
// not HDF5), otherwise. `kind` names the file in a message ("run file", "state file"). A file
// already checked by this process and unchanged since (same inode, size and time) is not read
// again.
Seal check_file(const std::string& path, const char* kind);

// As check_file, but the problem is returned, in words without the path ("" when none), and
// `seal` set when there is none.
std::string file_problem(const std::string& path, const char* kind, Seal& seal);

// Writes the seal of the file at `path`, created with a user block of kSealBytes and closed.
// Throws OutputError.
void seal_file(const std::string& path);

}  // namespace cohdem::run_file_detail
