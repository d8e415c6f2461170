/// \file YamlReader.h
/// Internal to cgrasp's file readers (arm, scene, camera), not part of the public API: the
/// checks they share, each failing with one InputError line that names the file and the key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

namespace cgrasp::detail {

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  /// The name errors start with (a file path, or what the text came from).
  const std::string& source() const { return source_; }
  /// The document's root; malformed YAML fails with its line.
  YAML::Node load(const std::string& text) const;
  /// Throws InputError "source: key: problem" (no key part when `key` is empty).
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  /// Fails on the first key of `map` not in `allowed`; `where` prefixes its name.
  void checkKeys(const YAML::Node& map, const std::string& where,
                 const std::set<std::string>& allowed) const;
  /// map[key], failing when it is missing.
  YAML::Node required(const YAML::Node& map, const std::string& key,
                      const std::string& where) const;
  std::string scalar(const YAML::Node& node, const std::string& key) const;
  /// A finite number; NaN, infinities and text fail.
  double number(const YAML::Node& node, const std::string& key) const;

 private:
  std::string source_;
};

}  // namespace cgrasp::detail
