#pragma once
// Crash-safe writes of whole files: a file is built or edited aside (PATH.tmp), fsynced, and
// renamed over PATH, and the directory is fsynced, so a crash (SIGKILL, power loss) at any
// moment leaves either the old file or the new one at PATH, never a mixture. A stale PATH.tmp
// left by a crash is removed by the next write and ignored by readers.
#include <sys/types.h>

#include <functional>
#include <string>

namespace cohdem::run_file_detail {

// What a file of this mode is, in words ("a folder", "a FIFO (named pipe)", "a symbolic link").
std::string file_kind(mode_t mode);

// Durability of a file's data, or of the renames in a directory.
void fsync_path(const std::string& path, bool directory);
std::string directory_of(const std::string& path);

// Prepares PATH.tmp for a new write: a regular file there (the remains of an interrupted write) is
// removed; anything else (a folder, a FIFO, a link) is none of ours and throws InputFileError
// naming it, left as it is.
void clear_temporary(const std::string& tmp);
// The message clear_temporary would throw for `tmp` (something there that is not a regular file),
// or "": for checking every place a write will use before writing the first.
std::string foreign_temporary(const std::string& tmp);

// Calls `write(tmp)` to build a new file at PATH.tmp, then fsyncs it and renames it over PATH
// (replacing a file there). On any failure PATH is unchanged and PATH.tmp removed; the error is
// rethrown.
void write_aside_and_rename(const std::string& path, const std::function<void(const std::string& tmp)>& write);

// Copies PATH to PATH.tmp, calls `edit(tmp)` on the copy, then renames it over PATH likewise.
void edit_copy_and_rename(const std::string& path, const std::function<void(const std::string& tmp)>& edit);

}  // namespace cohdem::run_file_detail
