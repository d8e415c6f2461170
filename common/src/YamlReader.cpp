#include "cgrasp/common/detail/YamlReader.h"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cgrasp/common/InputError.h"

namespace cgrasp::detail {

namespace {
std::string joined(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

/// The 1-based line where a second document begins ("---" after content, or content after
/// "..."), else 0. Marker lines start in column 0, which a top-level mapping's values
/// (indented, or flow) never do.
int secondDocumentLine(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  bool content = false, ended = false;
  for (int number = 1; std::getline(in, line); ++number) {
    auto marker = [&line](const char* m) {
      return line.compare(0, 3, m) == 0 &&
             (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    };
    const bool start = marker("---");
    if (start && content) return number;
    if (marker("...")) {
      ended = true;
      continue;
    }
    const size_t first = line.find_first_not_of(" \t\r");
    std::string rest = start ? line.substr(3) : line;
    const size_t body = rest.find_first_not_of(" \t\r");
    const bool has_content =
        body != std::string::npos && rest[body] != '#' && !(first == 0 && line[0] == '%');
    if (has_content) {
      if (ended) return number;
      content = true;
    }
  }
  return 0;
}
}  // namespace

YAML::Node YamlReader::load(const std::string& text) const {
  try {
    YAML::Node root = YAML::Load(text);
    // Load reads the first document only: a second one would be ignored without a word.
    // (Not LoadAll: yaml-cpp 0.7's loops forever on some malformed inputs.)
    if (const int line = secondDocumentLine(text)) {
      fail("", "a second YAML document starts at line " + std::to_string(line) + "; expected one");
    }
    return root;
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
  // A quoted scalar is a string in YAML, whatever it spells ("525" is not 525): yaml-cpp
  // would convert it, so a number written as text would pass unnoticed.
  if (node.Tag() == "!") fail(key, "expected a number, got the quoted string \"" + text + "\"");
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
