#include "PngCodec.h"

#include <png.h>

#include <csetjmp>
#include <cstring>

#include "cgrasp/common/InputError.h"

namespace cgrasp::perception::detail {

namespace {

/// What libpng's callbacks share with the caller. libpng reports errors by a callback that
/// must not return, so it records the message and longjmps back to the setjmp in the
/// calling function; only C frames lie between the two, so no destructor is skipped.
/// 2^25 pixels: 5792 x 5792, far beyond any depth camera.
constexpr double kMaxPixels = 33554432.0;

struct Session {
  const std::string* in = nullptr;
  size_t pos = 0;
  std::string* out = nullptr;
  char message[256] = {};
};

Session* session(png_structp png) {
  return static_cast<Session*>(png_get_io_ptr(png));
}

void onError(png_structp png, png_const_charp message) {
  auto* s = static_cast<Session*>(png_get_error_ptr(png));
  std::strncpy(s->message, message ? message : "libpng error", sizeof(s->message) - 1);
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}  // benign (e.g. an unknown chunk)

void readBytes(png_structp png, png_bytep data, png_size_t length) {
  Session* s = session(png);
  if (s->pos + length > s->in->size()) png_error(png, "truncated file (ends inside the data)");
  std::memcpy(data, s->in->data() + s->pos, length);
  s->pos += length;
}

void writeBytes(png_structp png, png_bytep data, png_size_t length) {
  session(png)->out->append(reinterpret_cast<const char*>(data), length);
}

void flushBytes(png_structp) {}

[[noreturn]] void fail(const std::string& source, const std::string& problem) {
  throw InputError(source + ": " + problem);
}

}  // namespace

bool isPng(const std::string& bytes) {
  return bytes.size() >= 8 &&
         png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0;
}

PngPixels decodePng(const std::string& bytes, const std::string& source) {
  if (!isPng(bytes)) fail(source, "not a PNG file");
  Session s;
  s.in = &bytes;
  PngPixels image;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, onError, onWarning);
  if (!png) fail(source, "cannot initialise libpng");
  png_infop info = png_create_info_struct(png);
  // Everything with a destructor lives before the setjmp, so the longjmp skips none.
  std::vector<unsigned char> buffer;
  std::vector<png_bytep> rows;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    fail(source, std::string("corrupt PNG: ") + s.message);
  }
  png_set_read_fn(png, &s, readBytes);
  // libpng only warns of image data beyond the rows the header declares ("Too much image
  // data", "Extra compressed data"): a depth frame that is not the size it says is corrupt.
  png_set_benign_errors(png, 0);
  // 2^15 per side is far beyond any depth camera and keeps the buffers inside size_t.
  png_set_user_limits(png, 32768, 32768);
  png_read_info(png, info);
  const int color = png_get_color_type(png, info);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) {
    png_set_expand_gray_1_2_4_to_8(png);
  }
  if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // PNG is big-endian
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  // A header may claim any size in a few bytes: refuse before allocating for it.
  if (static_cast<double>(image.width) * image.height > kMaxPixels) {
    png_error(png, "image too large (more than 2^25 pixels)");
  }
  image.channels = png_get_channels(png, info);
  image.bit_depth = png_get_bit_depth(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  buffer.resize(row_bytes * static_cast<size_t>(image.height));
  rows.resize(static_cast<size_t>(image.height));
  for (size_t r = 0; r < rows.size(); ++r) rows[r] = buffer.data() + r * row_bytes;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);

  const size_t n = static_cast<size_t>(image.width) * image.height * image.channels;
  image.samples.resize(n);
  if (image.bit_depth == 16) {
    std::memcpy(image.samples.data(), buffer.data(), 2 * n);
  } else {
    for (size_t i = 0; i < n; ++i) image.samples[i] = buffer[i];
  }
  return image;
}

std::string encodePng(const PngPixels& image, const std::string& source) {
  std::string out;
  Session s;
  s.out = &out;
  const int bytes_per_sample = image.bit_depth == 16 ? 2 : 1;
  const size_t row_bytes = static_cast<size_t>(image.width) * image.channels * bytes_per_sample;
  std::vector<unsigned char> buffer(row_bytes * static_cast<size_t>(image.height));
  for (size_t i = 0; i < image.samples.size(); ++i) {
    if (bytes_per_sample == 2) {
      buffer[2 * i] = static_cast<unsigned char>(image.samples[i] >> 8);  // big-endian
      buffer[2 * i + 1] = static_cast<unsigned char>(image.samples[i] & 0xff);
    } else {
      buffer[i] = static_cast<unsigned char>(image.samples[i]);
    }
  }
  std::vector<png_bytep> rows(static_cast<size_t>(image.height));
  for (size_t r = 0; r < rows.size(); ++r) rows[r] = buffer.data() + r * row_bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &s, onError, onWarning);
  if (!png) fail(source, "cannot initialise libpng");
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fail(source, std::string("cannot encode PNG: ") + s.message);
  }
  png_set_write_fn(png, &s, writeBytes, flushBytes);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), image.bit_depth,
               image.channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Depth frames are written often by tests and tools: fast compression is plenty.
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace cgrasp::perception::detail
