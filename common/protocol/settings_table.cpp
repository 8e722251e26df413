// The table of every setting: key, name, type, range or names, and where
// its value goes in SessionSettings.

#include <array>
#include <type_traits>

#include "protocol/limits.h"
#include "protocol/settings.h"

namespace paprsek::proto {
namespace {

using K = SettingKey;
using T = ValueType;
using S = SessionSettings;

/// Stores a validated value into the field `M` points to, whatever its type.
template <auto M>
void store(S& s, const Value& v) {
  using Field = std::remove_reference_t<decltype(s.*M)>;
  if constexpr (std::is_same_v<Field, bool>)
    s.*M = std::get<bool>(v);
  else if constexpr (std::is_same_v<Field, double>)
    s.*M = std::get<double>(v);
  else
    s.*M = Field(std::get<int64_t>(v));  // ints and named values (enums)
}

/// Reads the field `M` points to as the value that travels for it.
template <auto M>
std::optional<Value> load(const S& s) {
  using Field = std::remove_cvref_t<decltype(s.*M)>;
  if constexpr (std::is_same_v<Field, bool> || std::is_same_v<Field, double>)
    return Value(s.*M);
  else
    return Value(int64_t(s.*M));
}

void storeMaxDepth(S& s, const Value& v) {
  int64_t depth = std::get<int64_t>(v);
  s.maxDepth = depth < 0 ? std::nullopt : std::optional<int>(int(depth));
}
std::optional<Value> loadMaxDepth(const S& s) { return Value(int64_t(s.maxDepth.value_or(-1))); }

void ignore(S&, const Value&) {}
std::optional<Value> nothing(const S&) { return std::nullopt; }

/// Where a setting's value lives in SessionSettings, both ways.
struct Access {
  void (*apply)(S&, const Value&);
  std::optional<Value> (*read)(const S&);
};
template <auto M>
constexpr Access field() {
  return {store<M>, load<M>};
}
constexpr Access kMaxDepthField{storeMaxDepth, loadMaxDepth};
constexpr Access kAction{ignore, nothing};

constexpr SettingInfo integer(K key, std::string_view name, double min, double max, Access a) {
  return {key, name, T::Int, min, max, {}, {}, a.apply, a.read};
}
constexpr SettingInfo boolean(K key, std::string_view name, Access a) {
  return {key, name, T::Bool, 0, 1, {}, {}, a.apply, a.read};
}
constexpr SettingInfo number(K key, std::string_view name, double min, double max, Access a) {
  return {key, name, T::Float, min, max, {}, {}, a.apply, a.read};
}
constexpr SettingInfo named(K key, std::string_view name, std::span<const std::string_view> names,
                            Access a) {
  return {key, name, T::Int, 0, double(names.size() - 1), names, {}, a.apply, a.read};
}
constexpr SettingInfo oneOf(K key, std::string_view name, std::span<const int64_t> allowed,
                            Access a) {
  return {key,     name,    T::Int, double(allowed.front()), double(allowed.back()), {},
          allowed, a.apply, a.read};
}

// Named values in wire order (the enums in settings.h).
constexpr std::string_view kTracers[] = {"reference", "fast"};
constexpr std::string_view kAccels[] = {"bvh", "kdtree"};
constexpr std::string_view kFills[] = {"exact", "interpolate"};
constexpr std::string_view kEdges[] = {"trace", "fill"};
constexpr std::string_view kStreamModes[] = {"jpeg", "grid"};
constexpr int64_t kScales[] = {1, 2, 4};
constexpr int64_t kPacketWidths[] = {1, 4, 8, 16};
// The renderer's bounds for the adaptive grid (SubsampleSettings).
constexpr int kMaxGridDimension = 2048;
constexpr int kMaxGridDepth = 12;

const std::array kSettings{
    integer(K::Width, "width", 1, kMaxFrameDimension, field<&S::width>()),
    integer(K::Height, "height", 1, kMaxFrameDimension, field<&S::height>()),
    integer(K::MaxDepth, "max_depth", -1, 16, kMaxDepthField),
    integer(K::SamplesPerAxis, "samples_per_axis", 1, 8, field<&S::samplesPerAxis>()),
    boolean(K::Shadows, "shadows", field<&S::shadows>()),
    boolean(K::Textures, "textures", field<&S::textures>()),
    oneOf(K::Scale, "scale", kScales, field<&S::scale>()),
    named(K::Tracer, "tracer", kTracers, field<&S::tracer>()),
    named(K::Accel, "accel", kAccels, field<&S::accel>()),
    oneOf(K::PacketWidth, "packet_width", kPacketWidths, field<&S::packetWidth>()),
    boolean(K::ShadowCache, "shadow_cache", field<&S::shadowCache>()),
    boolean(K::ShadowVolumes, "shadow_volumes", field<&S::shadowVolumes>()),
    boolean(K::Precompute, "precompute", field<&S::precompute>()),
    boolean(K::EyeAtOrigin, "eye_at_origin", field<&S::eyeAtOrigin>()),
    boolean(K::ScreenBounds, "screen_bounds", field<&S::screenBounds>()),
    boolean(K::LightBuffers, "light_buffers", field<&S::lightBuffers>()),
    boolean(K::Subsample, "subsample", field<&S::subsample>()),
    integer(K::GridWidth, "grid_width", 1, kMaxGridDimension, field<&S::gridWidth>()),
    integer(K::GridHeight, "grid_height", 1, kMaxGridDimension, field<&S::gridHeight>()),
    integer(K::GridDepth, "grid_depth", 0, kMaxGridDepth, field<&S::gridDepth>()),
    named(K::Fill, "fill", kFills, field<&S::fill>()),
    named(K::Edge, "edge", kEdges, field<&S::edge>()),
    boolean(K::EdgeCornerObjectsOnly, "edge_corner_objects_only",
            field<&S::edgeCornerObjectsOnly>()),
    number(K::Contrast, "contrast", 0, 1, field<&S::contrast>()),
    number(K::EdgeContrast, "edge_contrast", 0, 1, field<&S::edgeContrast>()),
    named(K::StreamMode, "stream_mode", kStreamModes, field<&S::streamMode>()),
    integer(K::JpegQuality, "jpeg_quality", 1, 100, field<&S::jpegQuality>()),
    boolean(K::Refinement, "refinement", field<&S::refinement>()),
    integer(K::RefineDelayMs, "refine_delay_ms", 0, 60000, field<&S::refineDelayMs>()),
    number(K::AnimationTime, "animation_time", -1e9, 1e9, kAction),
    boolean(K::AnimationPaused, "animation_paused", field<&S::animationPaused>()),
};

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

void applySetting(SessionSettings& s, const SettingEntry& e) {
  if (const SettingInfo* info = findSetting(uint16_t(e.key))) info->apply(s, e.value);
}

}  // namespace paprsek::proto
