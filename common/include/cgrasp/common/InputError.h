/// \file InputError.h
/// The one exception type for bad user input (files, keys, values) across cgrasp, in the
/// small shared module for errors and file reading (`cgrasp::common`).
#pragma once

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cgrasp {

/// `text` on one line: control characters (a newline from a quoted input, say) written as
/// escapes, so that what the user sees is always a single line.
inline std::string oneLine(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    }
  }
  return out;
}

/// Thrown for malformed or out-of-contract input. what() is a single line that
/// names the offending file, key or value; the CLI prints it and exits with code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(oneLine(message)) {}
};

/// Throws InputError "<key>: <rule>, got <value>" unless `value` is finite and `ok`: the
/// check of one numeric option, NaN and infinities included.
inline void requireOption(double value, bool ok, const char* key, const char* rule) {
  if (std::isfinite(value) && ok) return;
  std::ostringstream os;
  os << key << ": " << rule << ", got " << value;
  throw InputError(os.str());
}

}  // namespace cgrasp
