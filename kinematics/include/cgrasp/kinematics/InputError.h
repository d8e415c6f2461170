/// \file InputError.h
/// The one exception type for bad user input (files, keys, values) across cgrasp.
#pragma once

#include <stdexcept>
#include <string>

namespace cgrasp {

/// Thrown for malformed or out-of-contract input. what() is a single line that
/// names the offending file, key or value; the CLI prints it and exits with code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace cgrasp
