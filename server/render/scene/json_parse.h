#pragma once
// JSON text to an nlohmann document, for json_reader.cpp alone. The parse
// follows the document's path, so that errors found while parsing (a
// repeated key, a number out of range, nesting too deep) name their JSON
// pointer, and takes time linear in the text.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace paprsek::json_detail {

using Json = nlohmann::ordered_json;

inline constexpr size_t kTextBudget = 60;  // characters of a value or pointer shown in a message
inline constexpr int kMaxNesting = 512;    // JSON nesting accepted at all

/// A key as a JSON pointer token ("~" as "~0", "/" as "~1").
std::string escapePointerToken(std::string_view key);

/// Throws SceneError: "<source>: line L, column C: <reason>" for a syntax
/// error, else "<source>: <pointer>: " and "duplicate field", "nested
/// deeper than 512 levels" or "expected a finite number, got 1e999".
Json parseJson(std::string_view text, const std::string& source);

}  // namespace paprsek::json_detail
