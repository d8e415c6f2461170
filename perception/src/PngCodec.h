// PNG encoding and decoding through libpng, for Image.cpp. Private to the module: the public
// API is the DepthImage / RgbImage readers and writers of Image.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cgrasp::perception::detail {

/// A decoded PNG, as stored: `channels` samples of `bit_depth` (8 or 16) bits per pixel,
/// row-major; 16-bit samples are already in host order.
struct PngPixels {
  int width = 0;
  int height = 0;
  int channels = 0;   ///< 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA (palettes are expanded)
  int bit_depth = 0;  ///< 8 or 16 (1, 2 and 4-bit grey is expanded to 8)
  std::vector<std::uint16_t> samples;
};

/// True when the bytes start with the PNG signature.
bool isPng(const std::string& bytes);

/// Decodes a PNG held in memory. Throws InputError "<source>: <problem>" on a truncated or
/// corrupt file (libpng's own message, one line).
PngPixels decodePng(const std::string& bytes, const std::string& source);

/// Encodes samples (values up to 2^bit_depth - 1) as a PNG; `channels` 1 or 3, `bit_depth`
/// 8 or 16. Throws InputError naming `source` when libpng fails.
std::string encodePng(const PngPixels& image, const std::string& source);

}  // namespace cgrasp::perception::detail
