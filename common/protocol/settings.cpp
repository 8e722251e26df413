// Settings: validation against the table, the wire form, the text form.

#include "protocol/settings.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace paprsek::proto {
namespace {

using T = ValueType;

std::string keyText(uint16_t key) {
  char text[8];
  auto [end, ec] = std::to_chars(text, text + sizeof text, key, 16);
  (void)ec;
  return "setting key 0x" + std::string(text, end);
}

std::string boundText(const SettingInfo& info, double bound) {
  return valueText(info.type == T::Int ? Value(int64_t(bound)) : Value(bound));
}

/// "0..1 (jpeg, grid)", "one of 1, 4, 8, 16" or "1..4096".
std::string rangeText(const SettingInfo& info) {
  std::string text;
  if (!info.allowed.empty()) {
    for (int64_t v : info.allowed) text += (text.empty() ? "one of " : ", ") + std::to_string(v);
    return text;
  }
  text = boundText(info, info.min) + ".." + boundText(info, info.max);
  if (info.names.empty()) return text;
  std::string names;
  for (std::string_view n : info.names) names += (names.empty() ? "" : ", ") + std::string(n);
  return text + " (" + names + ")";
}

std::optional<Value> namedValue(const SettingInfo& info, std::string_view text) {
  auto it = std::find(info.names.begin(), info.names.end(), text);
  if (it == info.names.end()) return std::nullopt;
  return int64_t(it - info.names.begin());
}

Value parseValue(const SettingInfo& info, std::string_view text) {
  std::string name(info.name);
  if (info.type == T::Bool) {
    if (text == "true" || text == "on" || text == "1") return true;
    if (text == "false" || text == "off" || text == "0") return false;
    throw std::invalid_argument(name + ": expected true or false, got '" + std::string(text) + "'");
  }
  if (auto v = namedValue(info, text)) return *v;
  const char* end = text.data() + text.size();
  if (info.type == T::Int) {
    int64_t v = 0;
    auto [p, ec] = std::from_chars(text.data(), end, v);
    if (ec == std::errc() && p == end) return v;
  } else {
    double v = 0;
    auto [p, ec] = std::from_chars(text.data(), end, v);
    if (ec == std::errc() && p == end) return v;
  }
  throw std::invalid_argument(name + ": '" + std::string(text) + "' is not " +
                              (info.names.empty() ? "" : rangeText(info) + " nor ") +
                              (info.type == T::Int ? "an integer" : "a number"));
}

}  // namespace

std::optional<std::string> settingError(const SettingInfo& info, const Value& value) {
  std::string name(info.name);
  if (valueType(value) != info.type)
    return name + ": expected a " + valueTypeName(info.type) + ", got a " +
           valueTypeName(valueType(value));
  if (info.type == T::Bool) return std::nullopt;
  double v = 0;
  if (auto* i = std::get_if<int64_t>(&value)) v = double(*i);
  if (auto* d = std::get_if<double>(&value)) v = *d;
  bool fits = v >= info.min && v <= info.max;
  if (fits && !info.allowed.empty())
    fits = std::find(info.allowed.begin(), info.allowed.end(), std::get<int64_t>(value)) !=
           info.allowed.end();
  if (fits) return std::nullopt;
  return name + ": expected " + rangeText(info) + ", got " + valueText(value);
}

void writeSettingEntry(WireWriter& w, const SettingEntry& e) {
  w.u16(uint16_t(e.key));
  writeValue(w, e.value);
}

SettingEntry readSettingEntry(WireReader& r) {
  uint16_t key = r.u16();
  const SettingInfo* info = findSetting(key);
  if (!info) r.fail(ErrorCode::InvalidValue, "unknown " + keyText(key));
  Value value = readValue(r, std::string(info->name));
  if (auto error = settingError(*info, value)) r.fail(ErrorCode::InvalidValue, *error);
  return {info->key, value};
}

SettingEntry parseSettingText(std::string_view text) {
  size_t eq = text.find('=');
  if (eq == std::string_view::npos)
    throw std::invalid_argument("expected name=value, got '" + std::string(text) + "'");
  std::string_view name = text.substr(0, eq);
  const SettingInfo* info = findSetting(name);
  if (!info) throw std::invalid_argument("unknown setting '" + std::string(name) + "'");
  Value value = parseValue(*info, text.substr(eq + 1));
  if (auto error = settingError(*info, value)) throw std::invalid_argument(*error);
  return {info->key, value};
}

}  // namespace paprsek::proto
