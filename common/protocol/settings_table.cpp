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

void storeMaxDepth(S& s, const Value& v) {
  int64_t depth = std::get<int64_t>(v);
  s.maxDepth = depth < 0 ? std::nullopt : std::optional<int>(int(depth));
}

void ignore(S&, const Value&) {}

constexpr SettingInfo integer(K key, std::string_view name, double min, double max,
                              void (*apply)(S&, const Value&)) {
  return {key, name, T::Int, min, max, {}, {}, apply};
}
constexpr SettingInfo boolean(K key, std::string_view name, void (*apply)(S&, const Value&)) {
  return {key, name, T::Bool, 0, 1, {}, {}, apply};
}
constexpr SettingInfo number(K key, std::string_view name, double min, double max,
                             void (*apply)(S&, const Value&)) {
  return {key, name, T::Float, min, max, {}, {}, apply};
}
constexpr SettingInfo named(K key, std::string_view name, std::span<const std::string_view> names,
                            void (*apply)(S&, const Value&)) {
  return {key, name, T::Int, 0, double(names.size() - 1), names, {}, apply};
}
constexpr SettingInfo oneOf(K key, std::string_view name, std::span<const int64_t> allowed,
                            void (*apply)(S&, const Value&)) {
  return {key, name, T::Int, double(allowed.front()), double(allowed.back()), {}, allowed, apply};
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
    integer(K::Width, "width", 1, kMaxFrameDimension, store<&S::width>),
    integer(K::Height, "height", 1, kMaxFrameDimension, store<&S::height>),
    integer(K::MaxDepth, "max_depth", -1, 16, storeMaxDepth),
    integer(K::SamplesPerAxis, "samples_per_axis", 1, 8, store<&S::samplesPerAxis>),
    boolean(K::Shadows, "shadows", store<&S::shadows>),
    boolean(K::Textures, "textures", store<&S::textures>),
    oneOf(K::Scale, "scale", kScales, store<&S::scale>),
    named(K::Tracer, "tracer", kTracers, store<&S::tracer>),
    named(K::Accel, "accel", kAccels, store<&S::accel>),
    oneOf(K::PacketWidth, "packet_width", kPacketWidths, store<&S::packetWidth>),
    boolean(K::ShadowCache, "shadow_cache", store<&S::shadowCache>),
    boolean(K::ShadowVolumes, "shadow_volumes", store<&S::shadowVolumes>),
    boolean(K::Precompute, "precompute", store<&S::precompute>),
    boolean(K::EyeAtOrigin, "eye_at_origin", store<&S::eyeAtOrigin>),
    boolean(K::ScreenBounds, "screen_bounds", store<&S::screenBounds>),
    boolean(K::Subsample, "subsample", store<&S::subsample>),
    integer(K::GridWidth, "grid_width", 1, kMaxGridDimension, store<&S::gridWidth>),
    integer(K::GridHeight, "grid_height", 1, kMaxGridDimension, store<&S::gridHeight>),
    integer(K::GridDepth, "grid_depth", 0, kMaxGridDepth, store<&S::gridDepth>),
    named(K::Fill, "fill", kFills, store<&S::fill>),
    named(K::Edge, "edge", kEdges, store<&S::edge>),
    boolean(K::EdgeCornerObjectsOnly, "edge_corner_objects_only", store<&S::edgeCornerObjectsOnly>),
    number(K::Contrast, "contrast", 0, 1, store<&S::contrast>),
    named(K::StreamMode, "stream_mode", kStreamModes, store<&S::streamMode>),
    integer(K::JpegQuality, "jpeg_quality", 1, 100, store<&S::jpegQuality>),
    boolean(K::Refinement, "refinement", store<&S::refinement>),
    integer(K::RefineDelayMs, "refine_delay_ms", 0, 60000, store<&S::refineDelayMs>),
    number(K::AnimationTime, "animation_time", -1e9, 1e9, ignore),
    boolean(K::AnimationPaused, "animation_paused", store<&S::animationPaused>),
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
