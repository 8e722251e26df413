#include "render/scene/json_reader.h"

#include <cfloat>
#include <cmath>

#include "render/scene/json_parse.h"
#include "render/scene/scene_loader.h"

namespace paprsek {

using json_detail::Json;

struct JsonDocument::Impl {
  Json root;
  std::string source;
};

struct JsonAccess {
  static const Json& json(const JsonValue& v) { return *static_cast<const Json*>(v.value_); }
  static JsonValue make(const Json& j, const std::string& source) { return {&j, &source, ""}; }
};

namespace {

using json_detail::escapePointerToken;
using json_detail::kTextBudget;

constexpr int kTextDepth = 3;  // nesting levels shown in a message

std::string dump(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

// Renders about kTextBudget characters at most, kTextDepth levels deep at most.
void render(const Json& j, std::string& out, int depth) {
  if (!j.is_structured()) {
    out += dump(j);
    return;
  }
  bool object = j.is_object();
  if (!j.empty() && depth >= kTextDepth) {
    out += object ? "{...}" : "[...]";
    return;
  }
  out += object ? '{' : '[';
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it != j.begin()) out += ',';
    if (out.size() > kTextBudget) {
      out += "...";
      break;
    }
    if (object) out += dump(Json(it.key())) + ':';
    render(it.value(), out, depth + 1);
  }
  out += object ? '}' : ']';
}

std::string shorten(std::string s) {
  if (s.size() <= kTextBudget + 20) return s;
  size_t cut = kTextBudget;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // UTF-8
  return s.substr(0, cut) + "...";
}

std::string join(const std::vector<std::string_view>& words, bool quoted) {
  std::string out;
  for (std::string_view w : words) {
    if (!out.empty()) out += ", ";
    out += quoted ? "\"" + std::string(w) + "\"" : std::string(w);
  }
  return out;
}

std::string formatNumber(double x) {
  if (std::floor(x) == x && std::fabs(x) < 1e15) return std::to_string(int64_t(x));
  return Json(x).dump();
}

}  // namespace

JsonDocument::JsonDocument(std::string_view text, std::string source)
    : impl_(std::make_unique<Impl>()) {
  impl_->source = std::move(source);
  impl_->root = json_detail::parseJson(text, impl_->source);
}

JsonDocument::~JsonDocument() = default;

JsonValue JsonDocument::root() const { return JsonAccess::make(impl_->root, impl_->source); }

const std::string& JsonDocument::source() const { return impl_->source; }

std::string JsonValue::where() const {
  return pointer_.empty() ? *source_ : *source_ + ": " + pointer_;
}

void JsonValue::fail(std::string_view message) const {
  throw SceneError(where() + ": " + std::string(message));
}

void JsonValue::expected(std::string_view what) const {
  fail("expected " + std::string(what) + ", got " + text());
}

std::string JsonValue::text() const {
  std::string out;
  render(JsonAccess::json(*this), out, 0);
  return shorten(std::move(out));
}

bool JsonValue::isObject() const { return JsonAccess::json(*this).is_object(); }
bool JsonValue::isArray() const { return JsonAccess::json(*this).is_array(); }
bool JsonValue::isString() const { return JsonAccess::json(*this).is_string(); }
bool JsonValue::isNumber() const { return JsonAccess::json(*this).is_number(); }

JsonValue JsonValue::child(std::string_view key, const void* value) const {
  return {value, source_, pointer_ + "/" + escapePointerToken(key)};
}

void JsonValue::checkKeys(const std::vector<std::string_view>& allowed) const {
  if (!isObject()) expected("an object");
  const Json& j = JsonAccess::json(*this);
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (std::string_view a : allowed) known = known || a == it.key();
    if (!known) {
      child(it.key(), &it.value())
          .fail("unknown field (expected one of: " + join(allowed, false) + ")");
    }
  }
}

std::optional<JsonValue> JsonValue::find(std::string_view key) const {
  if (!isObject()) expected("an object");
  const Json& j = JsonAccess::json(*this);
  auto it = j.find(std::string(key));
  if (it == j.end()) return std::nullopt;
  return child(key, &*it);
}

JsonValue JsonValue::at(std::string_view key) const {
  auto v = find(key);
  if (!v) fail("missing field \"" + std::string(key) + "\"");
  return *v;
}

std::vector<std::pair<std::string, JsonValue>> JsonValue::members() const {
  if (!isObject()) expected("an object");
  const Json& j = JsonAccess::json(*this);
  std::vector<std::pair<std::string, JsonValue>> out;
  for (auto it = j.begin(); it != j.end(); ++it)
    out.emplace_back(it.key(), child(it.key(), &it.value()));
  return out;
}

std::vector<JsonValue> JsonValue::items() const {
  if (!isArray()) expected("an array");
  const Json& j = JsonAccess::json(*this);
  std::vector<JsonValue> out;
  out.reserve(j.size());
  for (size_t i = 0; i < j.size(); ++i) out.push_back(child(std::to_string(i), &j[i]));
  return out;
}

std::vector<JsonValue> JsonValue::items(size_t n, std::string_view what) const {
  if (!isArray() || JsonAccess::json(*this).size() != n) expected(what);
  return items();
}

std::string JsonValue::string() const {
  if (!isString()) expected("a string");
  return JsonAccess::json(*this).get<std::string>();
}

float JsonValue::number() const {
  if (!isNumber()) expected("a number");
  double d = JsonAccess::json(*this).get<double>();
  if (!std::isfinite(d)) expected("a finite number");
  if (std::fabs(d) > double(FLT_MAX)) expected("a number of magnitude at most 3.4e38");
  return float(d);
}

float JsonValue::positive() const {
  float x = number();
  if (!(x > 0)) expected("a positive number");
  return x;
}

float JsonValue::nonNegative() const {
  float x = number();
  if (!(x >= 0)) expected("a number >= 0");
  return x;
}

float JsonValue::inRange(float lo, float hi) const {
  float x = number();
  if (!(x >= lo && x <= hi))
    expected("a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
  return x;
}

int64_t JsonValue::integer(int64_t lo, int64_t hi) const {
  const Json& j = JsonAccess::json(*this);
  std::string what = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (j.is_number_unsigned()) {
    uint64_t u = j.get<uint64_t>();
    if (hi < 0 || u > uint64_t(hi) || int64_t(u) < lo) expected(what);
    return int64_t(u);
  }
  if (j.is_number_integer()) {
    int64_t i = j.get<int64_t>();
    if (i < lo || i > hi) expected(what);
    return i;
  }
  double d = j.is_number() ? j.get<double>() : NAN;
  if (!(std::floor(d) == d && d >= double(lo) && d <= double(hi))) expected(what);
  return int64_t(d);
}

size_t JsonValue::choice(const std::vector<std::string_view>& choices) const {
  std::string what = "one of " + join(choices, true);
  if (!isString()) expected(what);
  const std::string& s = JsonAccess::json(*this).get_ref<const std::string&>();
  size_t i = 0;
  for (std::string_view c : choices) {
    if (c == s) return i;
    ++i;
  }
  expected(what);
}

Vec2 JsonValue::vec2() const {
  auto v = items(2, "an array of 2 numbers");
  for (const JsonValue& c : v)
    if (!c.isNumber()) expected("an array of 2 numbers");
  return {v[0].number(), v[1].number()};
}

Vec3 JsonValue::vec3() const {
  auto v = items(3, "an array of 3 numbers");
  for (const JsonValue& c : v)
    if (!c.isNumber()) expected("an array of 3 numbers");
  return {v[0].number(), v[1].number(), v[2].number()};
}

Vec3 JsonValue::vec3In(float lo, float hi, std::string_view what) const {
  Vec3 v = vec3();
  for (int i = 0; i < 3; ++i)
    if (!(v[i] >= lo && v[i] <= hi)) expected(what);
  return v;
}

Vec3 JsonValue::unitVector() const {
  Vec3 v = vec3();
  double x = v.x, y = v.y, z = v.z, len = std::sqrt(x * x + y * y + z * z);
  if (!(len > 0)) expected("a non-zero vector");
  return {float(x / len), float(y / len), float(z / len)};
}

}  // namespace paprsek
