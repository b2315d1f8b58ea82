#pragma once
// A text file written aside (PATH.tmp) and renamed into place once complete, so that a reader
// never sees half a file and an export that fails leaves nothing at PATH.
#include <cstdio>
#include <string>

namespace cohdem {

class TextOutput {
 public:
  // Throws std::runtime_error naming the path when PATH.tmp cannot be created.
  explicit TextOutput(const std::string& path);
  ~TextOutput();  // removes PATH.tmp unless committed
  TextOutput(const TextOutput&) = delete;
  TextOutput& operator=(const TextOutput&) = delete;

  std::FILE* file() { return file_; }
  // Flushes, closes and renames PATH.tmp over PATH; throws std::runtime_error naming the path
  // when a write failed (a full disk) or the rename does.
  void commit();

 private:
  std::string path_, temporary_;
  std::FILE* file_ = nullptr;
};

}  // namespace cohdem
