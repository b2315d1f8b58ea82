#pragma once
// Text labels composited onto a rendered image with FreeType, in DejaVu Sans (Debian's
// fonts-dejavu-core; COHDEM_FONT names another TrueType file). Without a font the labels are
// left out, with one warning.
#include "render/gl_renderer.hpp"

namespace cohdem::render {

void draw_text(Image& image, const Label& label);

// Width in pixels of a label's text (0 without a font), for layout.
double text_width(const std::string& text, double size_px);

}  // namespace cohdem::render
