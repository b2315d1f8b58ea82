#include "render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace cohdem::render {
namespace {

struct Font {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  Font() {
    const char* env = std::getenv("COHDEM_FONT");
    const std::string path = env ? env : "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    if (FT_Init_FreeType(&library) != 0 || !std::filesystem::exists(path) ||
        FT_New_Face(library, path.c_str(), 0, &face) != 0) {
      std::fprintf(stderr, "cohdem render: no font at %s: labels are left out\n", path.c_str());
      face = nullptr;
    }
  }
  ~Font() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

FT_Face face_at(double size_px) {
  static Font font;
  if (font.face) FT_Set_Pixel_Sizes(font.face, 0, FT_UInt(std::lround(size_px)));
  return font.face;
}

}  // namespace

double text_width(const std::string& text, double size_px) {
  FT_Face face = face_at(size_px);
  if (!face) return 0;
  double width = 0;
  for (unsigned char ch : text)
    if (FT_Load_Char(face, ch, FT_LOAD_DEFAULT) == 0) width += face->glyph->advance.x / 64.0;
  return width;
}

void draw_text(Image& image, const Label& label) {
  FT_Face face = face_at(label.size_px);
  if (!face) return;
  double pen = label.x;
  for (unsigned char ch : label.text) {
    if (FT_Load_Char(face, ch, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    const int x0 = int(std::lround(pen)) + g->bitmap_left, y0 = int(std::lround(label.y)) - g->bitmap_top;
    for (unsigned row = 0; row < g->bitmap.rows; ++row) {
      for (unsigned col = 0; col < g->bitmap.width; ++col) {
        const int x = x0 + int(col), y = y0 + int(row);
        if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
        const float coverage = g->bitmap.buffer[row * g->bitmap.pitch + col] / 255.0f * label.color.a;
        std::uint8_t* px = image.pixel(x, y);
        const float c[3] = {label.color.r, label.color.g, label.color.b};
        for (int k = 0; k < 3; ++k) px[k] = std::uint8_t(std::lround(px[k] * (1 - coverage) + 255 * c[k] * coverage));
      }
    }
    pen += g->advance.x / 64.0;
  }
}

}  // namespace cohdem::render
