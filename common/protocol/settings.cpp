#include "protocol/settings.h"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "protocol/limits.h"

namespace paprsek::proto {
namespace {

using K = SettingKey;
using T = ValueType;

constexpr std::array kSettings{
    SettingInfo{K::Width, "width", T::Int, 1, kMaxFrameDimension},
    SettingInfo{K::Height, "height", T::Int, 1, kMaxFrameDimension},
    SettingInfo{K::MaxDepth, "max_depth", T::Int, -1, 16},
    SettingInfo{K::SamplesPerAxis, "samples_per_axis", T::Int, 1, 8},
    SettingInfo{K::Shadows, "shadows", T::Bool, 0, 1},
    SettingInfo{K::Textures, "textures", T::Bool, 0, 1},
    SettingInfo{K::StreamMode, "stream_mode", T::Int, 0, 1},
    SettingInfo{K::JpegQuality, "jpeg_quality", T::Int, 1, 100},
    SettingInfo{K::Refinement, "refinement", T::Bool, 0, 1},
    SettingInfo{K::RefineDelayMs, "refine_delay_ms", T::Int, 0, 60000},
    SettingInfo{K::AnimationTime, "animation_time", T::Float, -1e9, 1e9},
    SettingInfo{K::AnimationPaused, "animation_paused", T::Bool, 0, 1},
};

std::string keyText(uint16_t key) {
  char text[8];
  auto [end, ec] = std::to_chars(text, text + sizeof text, key, 16);
  (void)ec;
  return "setting key 0x" + std::string(text, end);
}

Value parseValue(const SettingInfo& info, std::string_view text) {
  std::string name(info.name);
  if (info.type == T::Bool) {
    if (text == "true" || text == "on" || text == "1") return true;
    if (text == "false" || text == "off" || text == "0") return false;
    throw std::invalid_argument(name + ": expected true or false, got '" + std::string(text) + "'");
  }
  if (info.key == K::StreamMode && (text == "jpeg" || text == "grid"))
    return int64_t(text == "jpeg" ? StreamMode::Jpeg : StreamMode::Grid);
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
  throw std::invalid_argument(name + ": '" + std::string(text) + "' is not a" +
                              (info.type == T::Int ? "n integer" : " number"));
}

std::string boundText(const SettingInfo& info, double bound) {
  return valueText(info.type == T::Int ? Value(int64_t(bound)) : Value(bound));
}

}  // namespace

std::span<const SettingInfo> settingTable() { return kSettings; }

const SettingInfo* findSetting(uint16_t key) {
  for (const SettingInfo& s : kSettings)
    if (uint16_t(s.key) == key) return &s;
  return nullptr;
}

const SettingInfo* findSetting(std::string_view name) {
  for (const SettingInfo& s : kSettings)
    if (s.name == name) return &s;
  return nullptr;
}

std::optional<std::string> settingError(const SettingInfo& info, const Value& value) {
  std::string name(info.name);
  if (valueType(value) != info.type)
    return name + ": expected a " + valueTypeName(info.type) + ", got a " +
           valueTypeName(valueType(value));
  double v = 0;
  if (auto* i = std::get_if<int64_t>(&value)) v = double(*i);
  if (auto* d = std::get_if<double>(&value)) v = *d;
  if (info.type != T::Bool && !(v >= info.min && v <= info.max))
    return name + ": expected " + boundText(info, info.min) + ".." + boundText(info, info.max) +
           ", got " + valueText(value);
  return std::nullopt;
}

void applySetting(SessionSettings& s, const SettingEntry& e) {
  auto i = [&] { return int(std::get<int64_t>(e.value)); };
  auto b = [&] { return std::get<bool>(e.value); };
  switch (e.key) {
    case K::Width:
      s.width = i();
      break;
    case K::Height:
      s.height = i();
      break;
    case K::MaxDepth:
      s.maxDepth = i() < 0 ? std::nullopt : std::optional<int>(i());
      break;
    case K::SamplesPerAxis:
      s.samplesPerAxis = i();
      break;
    case K::Shadows:
      s.shadows = b();
      break;
    case K::Textures:
      s.textures = b();
      break;
    case K::StreamMode:
      s.streamMode = StreamMode(std::get<int64_t>(e.value));
      break;
    case K::JpegQuality:
      s.jpegQuality = i();
      break;
    case K::Refinement:
      s.refinement = b();
      break;
    case K::RefineDelayMs:
      s.refineDelayMs = i();
      break;
    case K::AnimationPaused:
      s.animationPaused = b();
      break;
    case K::AnimationTime:
      break;
  }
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
