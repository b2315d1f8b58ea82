#pragma once
// PNG output through libpng, with text metadata (tEXt chunks).
#include <string>
#include <utility>
#include <vector>

#include "render/gl_renderer.hpp"

namespace cohdem::render {

// Writes `path` + ".tmp" then renames it: an existing picture is replaced only by a complete one,
// and a failed write leaves neither a partial picture nor the temporary file.
// Throws std::runtime_error naming the path and the reason (the system's, for a full disk).
void write_png(const std::string& path, const Image& image,
               const std::vector<std::pair<std::string, std::string>>& metadata);

// The image and metadata of a PNG file (for tests and tools).
Image read_png(const std::string& path, std::vector<std::pair<std::string, std::string>>* metadata = nullptr);

}  // namespace cohdem::render
