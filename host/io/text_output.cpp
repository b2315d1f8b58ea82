#include "host/io/text_output.hpp"

#include <fmt/core.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "host/io/file_errors.hpp"

namespace cohdem {

TextOutput::TextOutput(const std::string& path) : path_(path), temporary_(path + ".tmp") {
  file_ = std::fopen(temporary_.c_str(), "w");
  if (!file_) throw OutputError(fmt::format("{}: cannot write: {}", path_, reason_of(errno)));
}

TextOutput::~TextOutput() {
  if (file_) {
    std::fclose(file_);
    std::remove(temporary_.c_str());
  }
}

void TextOutput::write(const std::function<void(std::FILE*)>& body) {
  try {
    body(file_);
  } catch (const std::system_error& e) {
    throw OutputError(fmt::format("{}: cannot write: {}", path_, e.code().message()));
  }
  commit();
}

void TextOutput::commit() {
  const bool written = std::ferror(file_) == 0 && std::fflush(file_) == 0;
  const int saved = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!written || !closed) {
    std::remove(temporary_.c_str());
    throw OutputError(fmt::format("{}: cannot write: {}", path_, reason_of(written ? errno : saved)));
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const int e = errno;
    std::remove(temporary_.c_str());
    throw OutputError(fmt::format("{}: cannot write: {}", path_, reason_of(e)));
  }
}

}  // namespace cohdem
