/// \file JsonReader.h
/// Internal to cgrasp's JSON readers (paths, plans, trajectories), not part of the public
/// API: parsing that fails with one InputError line naming the file.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace cgrasp::detail {

/// The JSON document in `text`, read from `source`. Throws InputError "source: malformed
/// JSON: ..." for a syntax error, for a NUL byte (nlohmann's lexer would end the input
/// there, so what follows would pass unread) and for a key given twice in one object
/// (nlohmann would keep the last, silently).
nlohmann::json parseJson(const std::string& text, const std::string& source);

}  // namespace cgrasp::detail
