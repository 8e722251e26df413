#pragma once
// Reading JSON with exact messages: every value knows its JSON pointer, so
// errors read "<source>: <pointer>: expected <what>, got <value>". Throws
// SceneError. nlohmann-json stays inside json_reader.cpp and json_parse.{h,cpp}.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "render/math/vec.h"

namespace paprsek {

class JsonValue;

/// A parsed JSON document; object keys keep their file order.
class JsonDocument {
 public:
  /// Syntax errors: "<source>: line L, column C: <reason>". Also rejects a
  /// key repeated in one object, a number beyond double range and nesting
  /// deeper than 512 levels, naming the JSON pointer.
  JsonDocument(std::string_view text, std::string source);
  ~JsonDocument();
  JsonDocument(const JsonDocument&) = delete;
  JsonDocument& operator=(const JsonDocument&) = delete;

  JsonValue root() const;
  const std::string& source() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A view of one value of a JsonDocument, which must outlive it.
class JsonValue {
 public:
  /// "<source>: <pointer>" (just the source at the root).
  std::string where() const;
  [[noreturn]] void fail(std::string_view message) const;
  /// Fails with "expected <what>, got <this value>".
  [[noreturn]] void expected(std::string_view what) const;
  /// Compact rendering for messages, shortened when long or deep.
  std::string text() const;

  bool isObject() const;
  bool isArray() const;
  bool isString() const;
  bool isNumber() const;

  // Objects (each fails unless this is one).
  /// Fails on the first key not in `allowed` ("unknown field ...").
  void checkKeys(const std::vector<std::string_view>& allowed) const;
  std::optional<JsonValue> find(std::string_view key) const;
  /// Fails with `missing field "key"` when absent.
  JsonValue at(std::string_view key) const;
  std::vector<std::pair<std::string, JsonValue>> members() const;

  // Arrays.
  std::vector<JsonValue> items() const;
  /// The items of an array of exactly n, else "expected <what>, got ...".
  std::vector<JsonValue> items(size_t n, std::string_view what) const;

  // Scalars.
  std::string string() const;
  /// Finite and within float range.
  float number() const;
  float positive() const;
  float nonNegative() const;
  float inRange(float lo, float hi) const;  // [lo, hi]
  int64_t integer(int64_t lo, int64_t hi) const;
  /// One of `choices`; returns its index.
  size_t choice(const std::vector<std::string_view>& choices) const;

  // Fixed-size vectors of numbers.
  Vec2 vec2() const;
  Vec3 vec3() const;
  /// A vector with no NaN/inf and every component in [lo, hi].
  Vec3 vec3In(float lo, float hi, std::string_view what) const;
  /// A non-zero vector, normalised (in double precision).
  Vec3 unitVector() const;

 private:
  friend struct JsonAccess;
  JsonValue(const void* value, const std::string* source, std::string pointer)
      : value_(value), source_(source), pointer_(std::move(pointer)) {}
  JsonValue child(std::string_view key, const void* value) const;

  const void* value_;  // a const nlohmann::ordered_json
  const std::string* source_;
  std::string pointer_;
};

/// An optional field: `read(value)` when `key` is present, else `fallback`.
/// `read` may be a JsonValue member (e.g. &JsonValue::positive) or a lambda.
template <typename T, typename Read>
T fieldOr(const JsonValue& object, std::string_view key, T fallback, Read read) {
  auto v = object.find(key);
  return v ? T(std::invoke(read, *v)) : fallback;
}

}  // namespace paprsek
