#include "cgrasp/common/detail/YamlReader.h"

#include <cmath>
#include <string>
#include <vector>

#include "cgrasp/common/InputError.h"

namespace cgrasp::detail {

namespace {
std::string joined(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}
}  // namespace

YAML::Node YamlReader::load(const std::string& text) const {
  try {
    // A second document ("---") would be ignored without a word: refuse it.
    std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1) {
      fail("", "holds " + std::to_string(documents.size()) +
                   " YAML documents (separated by ---); expected one");
    }
    return documents.empty() ? YAML::Node() : documents.front();
  } catch (const YAML::Exception& e) {
    fail("", "malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

void YamlReader::fail(const std::string& key, const std::string& problem) const {
  throw InputError(source_ + ": " + (key.empty() ? "" : key + ": ") + problem);
}

void YamlReader::checkKeys(const YAML::Node& map, const std::string& where,
                           const std::set<std::string>& allowed) const {
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) {
      fail(where.empty() ? "(top level)" : where,
           "a list or mapping stands where a key should (line " +
               std::to_string(kv.first.Mark().line + 1) + "; is a 'key:' missing?)");
    }
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) fail(joined(where, key), "unknown key");
  }
  // yaml-cpp keeps every entry of a repeated key and lookups find the first: a second
  // `wrap:` further down would be silently ignored.
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (!seen.insert(key).second) {
      fail(joined(where, key),
           "duplicate key (line " + std::to_string(kv.first.Mark().line + 1) + ")");
    }
  }
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& key,
                                const std::string& where) const {
  const YAML::Node n = map[key];
  if (!n) fail(joined(where, key), "missing");
  return n;
}

std::string YamlReader::scalar(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(key, "expected a string");
  return node.as<std::string>();
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(key, "expected a number");
  const std::string text = node.as<std::string>();
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + text + "'");
  }
  if (!std::isfinite(value)) fail(key, "expected a finite number, got '" + text + "'");
  return value;
}

}  // namespace cgrasp::detail
