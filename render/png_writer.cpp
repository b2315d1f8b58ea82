#include "render/png_writer.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <utility>

namespace cohdem::render {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

struct File {
  std::FILE* f;
  ~File() {
    if (f) std::fclose(f);
  }
};

// libpng's errors end the write through its jump buffer, their text (with the system's reason
// when a write failed, a full disk) kept for the message.
void on_png_error(png_structp png, png_const_charp message) {
  auto* why = static_cast<std::string*>(png_get_error_ptr(png));
  *why = message;
  if (errno != 0) *why += std::string(": ") + std::strerror(errno);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

// The image and its text chunks encoded into `f`. What has a destructor (`text`, `why`) lives in
// the caller's frame: a local of this function changed after setjmp would be indeterminate after
// the jump, and one made after it would have its destructor skipped.
void encode(std::FILE* f, const std::string& path, const Image& image, std::vector<png_text>& text, std::string* why) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, why, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    fail(path, "libpng could not start");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fail(path, "cannot be written: " + *why);
  }
  png_init_io(png, f);
  // Level 3 of 9: half the encoding time of the default for a few percent more bytes (the
  // pictures are large areas of one colour).
  png_set_compression_level(png, 3);
  // The pictures are opaque: RGB, the rows' alpha bytes skipped.
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!text.empty()) png_set_text(png, info, text.data(), int(text.size()));
  errno = 0;  // so that a reason on_png_error reports is this write's
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);
  for (int y = 0; y < image.height; ++y) png_write_row(png, const_cast<png_bytep>(image.pixel(0, y)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

}  // namespace

void write_png(const std::string& path, const Image& image,
               const std::vector<std::pair<std::string, std::string>>& metadata) {
  const std::string tmp = path + ".tmp";
  std::vector<png_text> text(metadata.size());
  for (std::size_t k = 0; k < metadata.size(); ++k) {
    text[k].compression = PNG_TEXT_COMPRESSION_NONE;
    text[k].key = const_cast<char*>(metadata[k].first.c_str());
    text[k].text = const_cast<char*>(metadata[k].second.c_str());
  }
  std::string why;  // libpng's reason, set by on_png_error
  try {
    File file{std::fopen(tmp.c_str(), "wb")};
    if (!file.f) fail(path, std::string("cannot be written: ") + std::strerror(errno));
    encode(file.f, path, image, text, &why);
    // A full disk shows at the last flush or at the close, after libpng's writes all succeeded.
    const bool flushed = std::fflush(file.f) == 0;
    const int error = errno;
    const bool closed = std::fclose(std::exchange(file.f, nullptr)) == 0;
    if (!flushed || !closed) fail(path, std::string("cannot be written: ") + std::strerror(flushed ? errno : error));
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);  // never a partial picture left beside the output
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    fail(path, "cannot be replaced: " + ec.message());
  }
}

Image read_png(const std::string& path, std::vector<std::pair<std::string, std::string>>* metadata) {
  File file{std::fopen(path.c_str(), "rb")};
  if (!file.f) fail(path, "no such file");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) fail(path, "libpng could not start");
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    fail(path, "not a readable PNG file");
  }
  png_init_io(png, file.f);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  Image image;
  image.width = int(png_get_image_width(png, info));
  image.height = int(png_get_image_height(png, info));
  image.rgba.resize(std::size_t(image.width) * image.height * 4);
  for (int y = 0; y < image.height; ++y) png_read_row(png, image.pixel(0, y), nullptr);
  png_read_end(png, info);
  if (metadata) {
    png_textp text = nullptr;
    const int n = png_get_text(png, info, &text, nullptr);
    for (int k = 0; k < n; ++k) metadata->emplace_back(text[k].key, text[k].text);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace cohdem::render
