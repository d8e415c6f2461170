// Drawing on an RgbImage for the detection overlay: anti-alias-free lines, polylines and a
// 5x7 bitmap font (lower-case letters, digits, '_', '-', '.'), clipped to the image. Private
// to the module; enough to label what was detected, not a graphics library.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "cgrasp/perception/Image.h"

namespace cgrasp::perception::raster {

using Color = std::array<std::uint8_t, 3>;

/// A `width`-pixel wide line from (x0, y0) to (x1, y1) (pixel centres at integers).
void line(RgbImage* image, double x0, double y0, double x1, double y1, const Color& color,
          int width = 1);
/// Text with its top-left corner at (x, y), each font pixel a `scale` x `scale` block, on a
/// dark box so it reads on any background.
void text(RgbImage* image, int x, int y, const std::string& s, const Color& color, int scale = 2);

}  // namespace cgrasp::perception::raster
