/// \file HandPng.h
/// PNG files assembled byte by byte in the tests (signature, IHDR, one zlib IDAT with filter
/// type 0 on every row, IEND, each chunk with its CRC-32), so a test of the reader checks it
/// against the PNG specification, not against the library's own writer.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

namespace cgrasp::test {

inline void appendBigEndian32(std::string* out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out->push_back(static_cast<char>((v >> shift) & 0xff));
}

inline void appendChunk(std::string* png, const std::string& type, const std::string& data) {
  appendBigEndian32(png, static_cast<std::uint32_t>(data.size()));
  const std::string body = type + data;
  png->append(body);
  appendBigEndian32(
      png, static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(body.data()),
                                            static_cast<uInt>(body.size()))));
}

/// A PNG of `samples` (row-major, `channels` per pixel) at `bit_depth` 8 or 16;
/// colour type 0 (grey) for one channel, 2 (RGB) for three. A `declared_height` other than
/// -1 goes into the header instead of `height` (a file whose data holds more rows).
inline std::string handPng(int width, int height, int channels, int bit_depth,
                           const std::vector<std::uint16_t>& samples, int declared_height = -1) {
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  appendBigEndian32(&ihdr, static_cast<std::uint32_t>(width));
  appendBigEndian32(&ihdr,
                    static_cast<std::uint32_t>(declared_height >= 0 ? declared_height : height));
  ihdr.push_back(static_cast<char>(bit_depth));
  ihdr.push_back(static_cast<char>(channels == 1 ? 0 : 2));
  ihdr.append(3, '\0');  // deflate, adaptive filtering, no interlace
  appendChunk(&png, "IHDR", ihdr);
  std::string raw;
  size_t k = 0;
  for (int y = 0; y < height; ++y) {
    raw.push_back('\0');  // filter type 0: the row as is
    for (int x = 0; x < width * channels; ++x, ++k) {
      if (bit_depth == 16) raw.push_back(static_cast<char>(samples[k] >> 8));  // big-endian
      raw.push_back(static_cast<char>(samples[k] & 0xff));
    }
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string idat(size, '\0');
  compress(reinterpret_cast<Bytef*>(idat.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
           static_cast<uLong>(raw.size()));
  idat.resize(size);
  appendChunk(&png, "IDAT", idat);
  appendChunk(&png, "IEND", "");
  return png;
}

}  // namespace cgrasp::test
