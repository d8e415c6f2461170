/// \file InputFile.h
/// Reading a user's input file whole, the one way every reader does it: a bounded read, so
/// that an endless "file" (/dev/zero, a FIFO left open) is an error instead of a hang.
#pragma once

#include <cstddef>
#include <string>

namespace cgrasp {

/// The largest input file read (64 MiB: a depth frame is under 2 MiB, a scene a few KiB).
constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// The bytes of `path`. Throws InputError "<path>: cannot open <what>" when it cannot be
/// opened, and "<path>: <what> is larger than 64 MiB" when it holds more than `max_bytes`.
std::string readInputFile(const std::string& path, const std::string& what,
                          std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace cgrasp
