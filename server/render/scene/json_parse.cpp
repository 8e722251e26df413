#include "render/scene/json_parse.h"

#include <optional>
#include <unordered_set>
#include <vector>

#include "render/scene/scene_loader.h"

namespace paprsek::json_detail {
namespace {

// nlohmann: "[json.exception.parse_error.101] parse error at line 1, column 5: <reason>".
std::string syntaxMessage(const std::string& what) {
  size_t at = what.find(" at line ");
  if (at != std::string::npos) return what.substr(at + 4);
  size_t colon = what.find("parse error");
  return "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon));
}

// nlohmann: "... number overflow parsing '1e999'".
std::optional<std::string> overflowedNumber(const nlohmann::detail::exception& e) {
  std::string what = e.what();
  size_t at = what.find("number overflow parsing '");
  if (e.id != 406 || at == std::string::npos || what.back() != '\'') return std::nullopt;
  at += 25;
  return what.substr(at, what.size() - 1 - at);
}

/// Builds the document from the parser's events, as nlohmann's own DOM
/// builder does, while keeping the path to the value being read. (Its
/// builder with a callback, which could keep the path too, scans an array
/// for discarded values after every object it closes: quadratic in the
/// length of the scene's object list.)
class DocumentBuilder final : public nlohmann::json_sax<Json> {
 public:
  explicit DocumentBuilder(const std::string& source) : source_(source) {}
  Json take() { return std::move(root_); }

  bool null() override { return add(nullptr); }
  bool boolean(bool b) override { return add(b); }
  bool number_integer(number_integer_t n) override { return add(n); }
  bool number_unsigned(number_unsigned_t n) override { return add(n); }
  bool number_float(number_float_t x, const string_t&) override { return add(x); }
  bool string(string_t& s) override { return add(std::move(s)); }
  bool binary(binary_t& b) override { return add(Json::binary(std::move(b))); }

  bool start_object(std::size_t) override { return open(Json::object(), false); }
  bool start_array(std::size_t) override { return open(Json::array(), true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    Frame& f = frames_.back();
    f.key = std::move(k);
    if (!f.keys.insert(f.key).second) throw SceneError(where() + ": duplicate field");
    // Keys are unique (just checked), so the member is appended rather
    // than looked up among the object's others.
    auto& members = static_cast<Json::object_t::Container&>(f.value->get_ref<Json::object_t&>());
    member_ = &members.emplace_back(f.key, nullptr).second;
    return true;
  }

  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    if (auto number = overflowedNumber(e))
      throw SceneError(where() + ": expected a finite number, got " + *number);
    if (dynamic_cast<const Json::out_of_range*>(&e)) throw SceneError(source_ + ": " + e.what());
    throw SceneError(source_ + ": " + syntaxMessage(e.what()));
  }

 private:
  struct Frame {
    Frame(Json* v, bool isArray) : value(v), array(isArray) {}
    Json* value;
    bool array;
    size_t index = 0;  // array: the item being read
    std::string key;   // object: the member being read
    std::unordered_set<std::string> keys;
  };

  /// Places a value where the parser is: the root, the next item of an
  /// array or the member whose key came last.
  template <class Value>
  Json* place(Value&& v) {
    if (frames_.empty()) return &(root_ = Json(std::forward<Value>(v)));
    Frame& f = frames_.back();
    if (!f.array) return &(*member_ = Json(std::forward<Value>(v)));
    f.value->emplace_back(std::forward<Value>(v));
    return &f.value->back();
  }
  template <class Value>
  bool add(Value&& v) {
    place(std::forward<Value>(v));
    itemDone();
    return true;
  }
  bool open(Json empty, bool array) {
    if (frames_.size() >= size_t(kMaxNesting)) {
      std::string at = pointer();
      at = at.substr(0, at.rfind('/', kTextBudget)) + "/...";  // at most kTextBudget + 4
      throw SceneError(source_ + ": " + at + ": nested deeper than " + std::to_string(kMaxNesting) +
                       " levels");
    }
    Json* value = place(std::move(empty));
    frames_.emplace_back(value, array);
    return true;
  }
  bool close() {
    frames_.pop_back();
    itemDone();
    return true;
  }
  void itemDone() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }

  std::string pointer() const {
    std::string out;
    for (const Frame& f : frames_)
      out += f.array ? "/" + std::to_string(f.index) : "/" + escapePointerToken(f.key);
    return out;
  }
  std::string where() const { return frames_.empty() ? source_ : source_ + ": " + pointer(); }

  const std::string& source_;
  Json root_;
  std::vector<Frame> frames_;
  Json* member_ = nullptr;  // the member whose key came last
};

}  // namespace

std::string escapePointerToken(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

Json parseJson(std::string_view text, const std::string& source) {
  DocumentBuilder builder(source);
  // The parser reports every error to the builder, which throws.
  Json::sax_parse(text.begin(), text.end(), &builder);
  return builder.take();
}

}  // namespace paprsek::json_detail
