/// \file TempFiles.h
/// Temporary files for tests: unique names (mkstemp), and every one removed when the test
/// program ends, so that a test which fails half-way (or forgets) leaves nothing behind.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgrasp::test {

/// Removes `path` when the test program ends, so that a test which fails half-way (or
/// forgets) leaves nothing in the temporary folder; removing it earlier is harmless.
inline void removeAtExit(const std::string& path) {
  static struct Registry {
    std::mutex mutex;
    std::vector<std::string> paths;
    ~Registry() {
      std::error_code ignored;  // gone already, or never made
      for (const auto& p : paths) std::filesystem::remove_all(p, ignored);
    }
  } registry;
  const std::lock_guard<std::mutex> lock(registry.mutex);
  registry.paths.push_back(path);
}

/// A fresh, empty temporary file (mkstemp), removed when the test program ends.
inline std::string uniqueTempFile(const std::string& stem, const std::string& suffix = "") {
  std::string pattern =
      (std::filesystem::temp_directory_path() / (stem + "_XXXXXX" + suffix)).string();
  const int fd = ::mkstemps(pattern.data(), static_cast<int>(suffix.size()));
  if (fd < 0) throw std::runtime_error("mkstemps failed for " + pattern);
  ::close(fd);
  removeAtExit(pattern);
  return pattern;
}

/// Writes `text` to a fresh temporary file and returns its path.
inline std::string writeTempFile(const std::string& stem, const std::string& suffix,
                                 const std::string& text) {
  const std::string path = uniqueTempFile(stem, suffix);
  std::ofstream(path) << text;
  return path;
}

}  // namespace cgrasp::test
