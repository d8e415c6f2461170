#include "cgrasp/perception/Image.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "PngCodec.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/common/InputFile.h"

namespace cgrasp::perception {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& problem) {
  throw InputError(source + ": " + problem);
}

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "cannot write the file");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) fail(path, "write failed");
}

/// Netpbm header reader: whitespace-separated tokens with '#' comments between them.
class HeaderReader {
 public:
  HeaderReader(const std::string& bytes, std::string source)
      : bytes_(bytes), source_(std::move(source)) {}

  long integer(const char* what) {
    skipSpaceAndComments();
    const size_t start = pos_;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    if (pos_ == start || pos_ - start > 9) {
      fail(source_, std::string("malformed header: expected the ") + what + " as a number");
    }
    return std::stol(bytes_.substr(start, pos_ - start));
  }

  double real(const char* what) {
    skipSpaceAndComments();
    const size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    const std::string token = bytes_.substr(start, pos_ - start);
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (token.empty() || end != token.c_str() + token.size() || !std::isfinite(v)) {
      fail(source_, std::string("malformed header: expected the ") + what + " as a number");
    }
    return v;
  }

  /// The single whitespace character that ends a binary header; returns the data offset.
  size_t endOfHeader() {
    if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      fail(source_, "malformed header: no whitespace before the pixel data");
    }
    return pos_ + 1;
  }

  size_t position() const { return pos_; }

 private:
  void skipSpaceAndComments() {
    while (pos_ < bytes_.size()) {
      if (std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
        ++pos_;
      } else if (bytes_[pos_] == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  const std::string& bytes_;
  std::string source_;
  size_t pos_ = 2;  // after the magic number
};

void requireSize(long w, long h, const std::string& source) {
  // 2^15 per side is far beyond any depth camera and keeps w * h * 4 well inside size_t.
  if (w <= 0 || h <= 0 || w > 32768 || h > 32768) {
    fail(source, "image size " + std::to_string(w) + "x" + std::to_string(h) +
                     " is out of range (1..32768 per side)");
  }
}

void requireData(size_t offset, size_t needed, const std::string& bytes,
                 const std::string& source) {
  const size_t have = bytes.size() > offset ? bytes.size() - offset : 0;
  if (have < needed) {
    fail(source, "truncated pixel data: expected " + std::to_string(needed) + " bytes, got " +
                     std::to_string(have));
  }
}

void requireScale(double depth_scale, const std::string& source) {
  if (!(depth_scale > 0.0) || !std::isfinite(depth_scale)) {
    fail(source, "depth scale must be a positive number of metres per unit");
  }
}

/// Width, height and maximum value of a Netpbm header, each checked.
struct NetpbmSize {
  long width, height, maxval;
};
NetpbmSize readNetpbmSize(HeaderReader& header, const std::string& source) {
  const long w = header.integer("width");
  const long h = header.integer("height");
  requireSize(w, h, source);
  const long maxval = header.integer("maximum value");
  if (maxval < 1 || maxval > 65535) {
    fail(source, "maximum value " + std::to_string(maxval) + " is out of range (1..65535)");
  }
  return {w, h, maxval};
}

DepthImage parsePgm(const std::string& bytes, const std::string& source, double depth_scale,
                    bool ascii) {
  HeaderReader header(bytes, source);
  const auto [w, h, maxval] = readNetpbmSize(header, source);
  DepthImage image(static_cast<int>(w), static_cast<int>(h));
  const size_t n = image.depth.size();
  if (ascii) {
    std::istringstream in(bytes.substr(header.position()));
    for (size_t i = 0; i < n; ++i) {
      long v = -1;
      if (!(in >> v))
        fail(source, "truncated pixel data: expected " + std::to_string(n) + " values, got " +
                         std::to_string(i));
      if (v < 0 || v > maxval) {
        fail(source, "pixel " + std::to_string(i) + " value " + std::to_string(v) +
                         " exceeds the maximum value " + std::to_string(maxval));
      }
      image.depth[i] = v > 0 ? static_cast<double>(v) * depth_scale : 0.0;
    }
    return image;
  }
  const size_t offset = header.endOfHeader();
  const size_t bpp = maxval > 255 ? 2 : 1;
  requireData(offset, n * bpp, bytes, source);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + offset);
  for (size_t i = 0; i < n; ++i) {
    // Netpbm stores 16-bit samples big-endian, whatever the host.
    const unsigned v = bpp == 2 ? (unsigned{data[2 * i]} << 8) | data[2 * i + 1] : data[i];
    image.depth[i] = v > 0 ? static_cast<double>(v) * depth_scale : 0.0;
  }
  return image;
}

bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

DepthImage parsePfm(const std::string& bytes, const std::string& source) {
  if (bytes.size() >= 2 && bytes[1] == 'F') {
    fail(source, "colour PFM (PF) is not a depth image; expected grey-scale 'Pf'");
  }
  HeaderReader header(bytes, source);
  const long w = header.integer("width");
  const long h = header.integer("height");
  requireSize(w, h, source);
  const double scale = header.real("scale");
  if (scale == 0.0) fail(source, "malformed header: PFM scale must not be 0");
  const size_t offset = header.endOfHeader();
  DepthImage image(static_cast<int>(w), static_cast<int>(h));
  requireData(offset, image.depth.size() * 4, bytes, source);
  const bool swap = (scale < 0.0) != hostIsLittleEndian();
  for (int v = 0; v < image.height; ++v) {
    // PFM rows run bottom to top.
    const size_t row = static_cast<size_t>(image.height - 1 - v);
    for (int u = 0; u < image.width; ++u) {
      unsigned char raw[4];
      std::memcpy(raw, bytes.data() + offset + 4 * (row * static_cast<size_t>(w) + u), 4);
      if (swap) {
        std::swap(raw[0], raw[3]);
        std::swap(raw[1], raw[2]);
      }
      float f = 0.0f;
      std::memcpy(&f, raw, 4);
      const double d = static_cast<double>(f);
      image.at(u, v) = (std::isfinite(d) && d > 0.0) ? d : 0.0;
    }
  }
  return image;
}

/// round(depth / depth_scale) in 1..65535, else 0 (no reading), as the sensor would store it.
std::uint16_t depthUnits(double depth, double depth_scale) {
  const double units = std::round(depth / depth_scale);
  return (std::isfinite(units) && units >= 1.0 && units <= 65535.0)
             ? static_cast<std::uint16_t>(units)
             : std::uint16_t{0};
}

DepthImage depthFromPng(const std::string& bytes, const std::string& source, double depth_scale) {
  const detail::PngPixels png = detail::decodePng(bytes, source);
  if (png.channels != 1 || png.bit_depth != 16) {
    fail(source, std::to_string(png.bit_depth) + "-bit PNG with " + std::to_string(png.channels) +
                     " channel(s): depth must be a 16-bit single-channel (grey) PNG");
  }
  DepthImage image(png.width, png.height);
  for (size_t i = 0; i < image.depth.size(); ++i) {
    const std::uint16_t v = png.samples[i];
    image.depth[i] = v > 0 ? static_cast<double>(v) * depth_scale : 0.0;
  }
  return image;
}

RgbImage colorFromPng(const std::string& bytes, const std::string& source) {
  const detail::PngPixels png = detail::decodePng(bytes, source);
  RgbImage image(png.width, png.height);
  const auto channels = static_cast<size_t>(png.channels);
  const unsigned max = png.bit_depth == 16 ? 65535u : 255u;
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    for (size_t c = 0; c < 3; ++c) {
      // Grey (+ alpha) replicates its one colour sample; RGBA drops alpha.
      const unsigned v = png.samples[i * channels + (channels >= 3 ? c : 0)];
      image.pixels[i][c] = static_cast<std::uint8_t>((v * 255u + max / 2) / max);
    }
  }
  return image;
}

bool endsWith(const std::string& s, const char* suffix) {
  const size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

}  // namespace

int DepthImage::validCount() const {
  int n = 0;
  for (double d : depth) n += (d > 0.0 && std::isfinite(d)) ? 1 : 0;
  return n;
}

DepthImage parseDepthImage(const std::string& bytes, const std::string& source,
                           double depth_scale) {
  requireScale(depth_scale, source);
  if (detail::isPng(bytes)) return depthFromPng(bytes, source, depth_scale);
  const std::string magic = bytes.substr(0, 2);
  if (magic == "P5") return parsePgm(bytes, source, depth_scale, false);
  if (magic == "P2") return parsePgm(bytes, source, depth_scale, true);
  if (magic == "Pf" || magic == "PF") return parsePfm(bytes, source);
  fail(source, "not a depth image: expected a 16-bit PNG, a PGM (P5/P2) or a grey-scale PFM (Pf)");
}

DepthImage readDepthImage(const std::string& path, double depth_scale) {
  return parseDepthImage(readInputFile(path, "depth image"), path, depth_scale);
}

void writeDepthPgm(const std::string& path, const DepthImage& image, double depth_scale) {
  requireScale(depth_scale, path);
  std::string bytes =
      "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n65535\n";
  const size_t header = bytes.size();
  bytes.resize(header + 2 * image.depth.size());
  for (size_t i = 0; i < image.depth.size(); ++i) {
    const unsigned v = depthUnits(image.depth[i], depth_scale);
    bytes[header + 2 * i] = static_cast<char>(v >> 8);
    bytes[header + 2 * i + 1] = static_cast<char>(v & 0xff);
  }
  writeFile(path, bytes);
}

void writeDepthPfm(const std::string& path, const DepthImage& image) {
  std::string bytes = "Pf\n" + std::to_string(image.width) + " " + std::to_string(image.height) +
                      "\n" + (hostIsLittleEndian() ? "-1.0" : "1.0") + "\n";
  const size_t header = bytes.size();
  bytes.resize(header + 4 * image.depth.size());
  for (int v = 0; v < image.height; ++v) {
    const size_t row = static_cast<size_t>(image.height - 1 - v);
    for (int u = 0; u < image.width; ++u) {
      const float f = static_cast<float>(image.at(u, v));
      std::memcpy(&bytes[header + 4 * (row * static_cast<size_t>(image.width) + u)], &f, 4);
    }
  }
  writeFile(path, bytes);
}

void writeDepthPng(const std::string& path, const DepthImage& image, double depth_scale) {
  requireScale(depth_scale, path);
  detail::PngPixels png;
  png.width = image.width;
  png.height = image.height;
  png.channels = 1;
  png.bit_depth = 16;
  png.samples.reserve(image.depth.size());
  for (double d : image.depth) png.samples.push_back(depthUnits(d, depth_scale));
  writeFile(path, detail::encodePng(png, path));
}

void writeDepthImage(const std::string& path, const DepthImage& image, double depth_scale) {
  if (endsWith(path, ".pfm")) {
    writeDepthPfm(path, image);
  } else if (endsWith(path, ".png")) {
    writeDepthPng(path, image, depth_scale);
  } else if (endsWith(path, ".pgm")) {
    writeDepthPgm(path, image, depth_scale);
  } else {
    // A PGM under "r.jpg" would mislead whoever opens it.
    throw InputError(path + ": a depth image is written as .png, .pgm or .pfm");
  }
}

RgbImage parsePpm(const std::string& bytes, const std::string& source) {
  if (bytes.substr(0, 2) != "P6") fail(source, "not a colour image: expected a binary PPM (P6)");
  HeaderReader header(bytes, source);
  const auto [w, h, maxval] = readNetpbmSize(header, source);
  const size_t offset = header.endOfHeader();
  RgbImage image(static_cast<int>(w), static_cast<int>(h));
  const size_t bps = maxval > 255 ? 2 : 1;
  requireData(offset, image.pixels.size() * 3 * bps, bytes, source);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + offset);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    for (size_t c = 0; c < 3; ++c) {
      const size_t k = 3 * i + c;
      const unsigned v = bps == 2 ? (unsigned{data[2 * k]} << 8) | data[2 * k + 1] : data[k];
      image.pixels[i][c] = static_cast<std::uint8_t>(
          (v * 255u + static_cast<unsigned>(maxval) / 2) / static_cast<unsigned>(maxval));
    }
  }
  return image;
}

RgbImage readPpm(const std::string& path) {
  return parsePpm(readInputFile(path, "colour image"), path);
}

void writePpm(const std::string& path, const RgbImage& image) {
  std::string bytes =
      "P6\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  for (const auto& p : image.pixels) bytes.append(reinterpret_cast<const char*>(p.data()), 3);
  writeFile(path, bytes);
}

RgbImage parseColorImage(const std::string& bytes, const std::string& source) {
  if (detail::isPng(bytes)) return colorFromPng(bytes, source);
  if (bytes.substr(0, 2) != "P6") {
    fail(source, "not a colour image: expected an 8-bit PNG or a binary PPM (P6)");
  }
  return parsePpm(bytes, source);
}

RgbImage readColorImage(const std::string& path) {
  return parseColorImage(readInputFile(path, "colour image"), path);
}

void writePng(const std::string& path, const RgbImage& image) {
  detail::PngPixels png;
  png.width = image.width;
  png.height = image.height;
  png.channels = 3;
  png.bit_depth = 8;
  png.samples.reserve(3 * image.pixels.size());
  for (const auto& p : image.pixels) png.samples.insert(png.samples.end(), p.begin(), p.end());
  writeFile(path, detail::encodePng(png, path));
}

void writeColorImage(const std::string& path, const RgbImage& image) {
  if (endsWith(path, ".ppm")) {
    writePpm(path, image);
  } else {
    writePng(path, image);
  }
}

}  // namespace cgrasp::perception
