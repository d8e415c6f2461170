/// \file Image.h
/// Depth and colour images and the files they come in (CONVENTIONS.md §9): 16-bit grey PNG
/// or PGM (the sensor's raw depth in integer units of the camera's depth scale, usually
/// millimetres, as Kinect, Xtion and RealSense recordings and the TUM and ROS tools store
/// it), 32-bit float PFM (metres), and 8-bit PNG or PPM colour. PNG goes through libpng
/// (see docs/PERCEPTION.md for why libpng); the Netpbm formats are simple enough to read
/// here. Malformed files are InputErrors that name the file and the problem.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cgrasp::perception {

/// A depth image: one value per pixel, row-major from the top-left corner, in metres along
/// the optical axis (the camera-frame z, not the ray length). 0 means "no reading", as in
/// the Kinect's raw stream.
struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<double> depth;

  DepthImage() = default;
  DepthImage(int w, int h) : width(w), height(h), depth(static_cast<size_t>(w) * h, 0.0) {}

  double at(int u, int v) const { return depth[index(u, v)]; }
  double& at(int u, int v) { return depth[index(u, v)]; }
  size_t index(int u, int v) const { return static_cast<size_t>(v) * width + u; }
  /// Number of pixels with a reading (positive and finite).
  int validCount() const;
};

/// An 8-bit RGB image, row-major from the top-left corner.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::array<std::uint8_t, 3>> pixels;

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h) {}

  const std::array<std::uint8_t, 3>& at(int u, int v) const { return pixels[index(u, v)]; }
  std::array<std::uint8_t, 3>& at(int u, int v) { return pixels[index(u, v)]; }
  size_t index(int u, int v) const { return static_cast<size_t>(v) * width + u; }
};

/// Reads a depth image, recognising the format from its magic number: a 16-bit grey PNG or a
/// binary (P5) or ASCII (P2) PGM of up to 16 bits, where a value v > 0 means v * depth_scale
/// metres (0: no reading); or a grey-scale PFM (Pf) in metres, where non-positive and
/// non-finite values mean no reading. An 8-bit or colour PNG is refused: it cannot hold
/// sensor depth.
/// Throws InputError "<path>: <problem>".
DepthImage readDepthImage(const std::string& path, double depth_scale);
/// The same from the file's bytes; `source` names them in messages.
DepthImage parseDepthImage(const std::string& bytes, const std::string& source, double depth_scale);

/// Writes a binary 16-bit PGM with round(depth / depth_scale) per pixel; depths that do not
/// fit into 1..65535 units are written as 0 (no reading), as the sensor would.
void writeDepthPgm(const std::string& path, const DepthImage& image, double depth_scale);
/// Writes a little-endian grey-scale PFM in metres (no quantisation).
void writeDepthPfm(const std::string& path, const DepthImage& image);
/// Writes a 16-bit grey PNG with round(depth / depth_scale) per pixel, as writeDepthPgm.
void writeDepthPng(const std::string& path, const DepthImage& image, double depth_scale);
/// Writes a depth image by the file name's extension: ".pfm" float metres, ".png" 16-bit
/// PNG, ".pgm" 16-bit PGM; InputError for any other name.
void writeDepthImage(const std::string& path, const DepthImage& image, double depth_scale);

/// Reads a binary (P6) PPM of 8 or 16 bits per channel (16 bits are scaled to 8).
RgbImage readPpm(const std::string& path);
RgbImage parsePpm(const std::string& bytes, const std::string& source);
/// Writes a binary 8-bit PPM.
void writePpm(const std::string& path, const RgbImage& image);

/// Reads a colour image by its magic number: an 8 or 16-bit PNG (RGB, RGBA: alpha dropped,
/// grey: replicated, 16 bits scaled to 8) or a binary PPM as readPpm.
RgbImage readColorImage(const std::string& path);
RgbImage parseColorImage(const std::string& bytes, const std::string& source);
/// Writes an 8-bit RGB PNG.
void writePng(const std::string& path, const RgbImage& image);
/// Writes a colour image by the file name's extension: ".ppm" PPM, else PNG.
void writeColorImage(const std::string& path, const RgbImage& image);

}  // namespace cgrasp::perception
