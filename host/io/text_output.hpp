#pragma once
// A text file written aside (PATH.tmp) and renamed into place once complete, so that a reader
// never sees half a file and an export that fails leaves nothing at PATH.
#include <cstdio>
#include <functional>
#include <string>

namespace cohdem {

class TextOutput {
 public:
  // Throws OutputError (file_errors.hpp) naming the path when PATH.tmp cannot be created.
  explicit TextOutput(const std::string& path);
  ~TextOutput();  // removes PATH.tmp unless committed
  TextOutput(const TextOutput&) = delete;
  TextOutput& operator=(const TextOutput&) = delete;

  // Calls `body` to print the text into PATH.tmp, then flushes, closes and renames it over PATH.
  // A write that fails (a full disk, which fmt::print reports by throwing) or a failed rename
  // throws OutputError naming the path and the system's reason; what `body` throws otherwise
  // passes unchanged (a run file that cannot be read).
  void write(const std::function<void(std::FILE*)>& body);

 private:
  void commit();

  std::string path_, temporary_;
  std::FILE* file_ = nullptr;
};

}  // namespace cohdem
