#include "cgrasp/common/detail/JsonReader.h"

#include <algorithm>
#include <set>
#include <vector>

#include "cgrasp/common/InputError.h"

namespace cgrasp::detail {

nlohmann::json parseJson(const std::string& text, const std::string& source) {
  if (text.find('\0') != std::string::npos) {
    throw InputError(source + ": malformed JSON: a NUL byte at offset " +
                     std::to_string(text.find('\0')));
  }
  // The keys seen in each open object, innermost last, and where each object is.
  std::vector<std::set<std::string>> keys;
  std::vector<std::string> where;
  std::string last_key;
  std::string duplicate;
  auto track = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) {
      where.push_back(where.empty() ? std::string() : where.back() + last_key + ".");
      keys.emplace_back();
    } else if (event == Event::object_end) {
      keys.pop_back();
      where.pop_back();
    } else if (event == Event::key) {
      last_key = parsed.get<std::string>();
      if (!keys.back().insert(last_key).second && duplicate.empty()) {
        duplicate = where.back() + last_key;
      }
    }
    return true;
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text, track);
  } catch (const nlohmann::json::exception& e) {  // parse errors, and numbers beyond double
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw InputError(source + ": malformed JSON: " + what);
  }
  if (!duplicate.empty()) {
    throw InputError(source + ": malformed JSON: key '" + duplicate + "' given twice");
  }
  return j;
}

}  // namespace cgrasp::detail
