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
  /// Fails on the first key of `map` not in `allowed`, and on a key given twice; `where`
  /// prefixes its name.
  void checkKeys(const YAML::Node& map, const std::string& where,
                 const std::set<std::string>& allowed) const;
  /// map[key], failing when it is missing.
  YAML::Node required(const YAML::Node& map, const std::string& key,
                      const std::string& where) const;
  std::string scalar(const YAML::Node& node, const std::string& key) const;
  /// Runs `parse`, turning any yaml-cpp exception that a check above did not foresee into
  /// a one-line InputError naming the source and the line.
  template <class Parse>
  auto guarded(Parse&& parse) const -> decltype(parse()) {
    try {
      return parse();
    } catch (const YAML::Exception& e) {
      fail("", "line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
  }
  /// A finite number; NaN, infinities and text fail.
  double number(const YAML::Node& node, const std::string& key) const;

 private:
  std::string source_;
};

}  // namespace cgrasp::detail
