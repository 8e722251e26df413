#include "app/settings_model.h"

#include <algorithm>

namespace paprsek::client {
namespace {

using proto::SettingEntry;
using proto::StreamMode;

// Setting names from docs/PROTOCOL.md; the grid ones arrive with adaptive
// subsampling, and until the protocol table has them the keys say so.
constexpr std::string_view kGridWidth = "grid_width", kGridHeight = "grid_height",
                           kGridDepth = "grid_depth";

Unavailable missing(std::string_view what, std::string_view name) {
  return {std::string(what) + " is not available: this protocol version has no '" +
          std::string(name) + "' setting"};
}

}  // namespace

SettingsModel::SettingsModel() {
  // A new session's defaults (docs/PROTOCOL.md), read through the
  // protocol's table so every setting it carries has one.
  const proto::SessionSettings defaults;
  for (const proto::SettingInfo& info : proto::settingTable())
    if (std::optional<proto::Value> v = info.read(defaults)) values_[uint16_t(info.key)] = *v;
}

void SettingsModel::apply(const std::vector<SettingEntry>& entries) {
  for (const SettingEntry& e : entries) {
    uint16_t key = uint16_t(e.key);
    if (e.key == proto::SettingKey::AnimationTime) continue;  // an action, not state
    if (auto it = values_.find(key); it != values_.end())
      before_[key] = it->second;
    else
      before_.erase(key);
    values_[key] = e.value;
  }
}

void SettingsModel::undo(const std::vector<SettingEntry>& entries) {
  for (const SettingEntry& e : entries) {
    uint16_t key = uint16_t(e.key);
    if (auto it = before_.find(key); it != before_.end())
      values_[key] = it->second;
    else
      values_.erase(key);
  }
}

void SettingsModel::observe(uint16_t key, const proto::Value& value) {
  if (proto::findSetting(key)) values_[key] = value;
}

std::optional<int64_t> SettingsModel::intValue(std::string_view name) const {
  const proto::SettingInfo* info = proto::findSetting(name);
  if (!info) return std::nullopt;
  auto it = values_.find(uint16_t(info->key));
  if (it == values_.end() || !std::holds_alternative<int64_t>(it->second)) return std::nullopt;
  return std::get<int64_t>(it->second);
}

bool SettingsModel::boolValue(std::string_view name, bool otherwise) const {
  const proto::SettingInfo* info = proto::findSetting(name);
  if (!info) return otherwise;
  auto it = values_.find(uint16_t(info->key));
  if (it == values_.end() || !std::holds_alternative<bool>(it->second)) return otherwise;
  return std::get<bool>(it->second);
}

Change SettingsModel::toggle(std::string_view name) {
  const proto::SettingInfo* info = proto::findSetting(name);
  if (!info || info->type != proto::ValueType::Bool) return missing(name, name);
  return std::vector<SettingEntry>{{info->key, !boolValue(name, false)}};
}

Change SettingsModel::cycleGrid() {
  const proto::SettingInfo* w = proto::findSetting(kGridWidth);
  const proto::SettingInfo* h = proto::findSetting(kGridHeight);
  if (!w || !h) return missing("the grid size", !w ? kGridWidth : kGridHeight);
  int64_t width = intValue(kGridWidth).value_or(80);
  size_t next = 0;  // the size after the current one; the first if none matches
  for (size_t i = 0; i < std::size(kGridSizes); ++i)
    if (kGridSizes[i][0] == width) next = (i + 1) % std::size(kGridSizes);
  std::vector<SettingEntry> change{{w->key, int64_t(kGridSizes[next][0])},
                                   {h->key, int64_t(kGridSizes[next][1])}};
  // A grid size means the adaptive grid is wanted.
  if (const proto::SettingInfo* on = proto::findSetting("subsample"))
    change.push_back({on->key, true});
  return change;
}

Change SettingsModel::stepDepth(int delta) {
  const proto::SettingInfo* d = proto::findSetting(kGridDepth);
  if (!d) return missing("the subdivision depth", kGridDepth);
  int64_t depth = intValue(kGridDepth).value_or(int64_t(d->min)) + delta;
  depth = std::clamp(depth, int64_t(d->min), int64_t(d->max));
  return std::vector<SettingEntry>{{d->key, depth}};
}

Change SettingsModel::setMode(StreamMode mode, bool serverHasGrid) {
  if (mode == StreamMode::Grid && !serverHasGrid)
    return Unavailable{"grid mode is not available from this server yet (it streams JPEG only)"};
  return std::vector<SettingEntry>{{proto::SettingKey::StreamMode, int64_t(mode)}};
}

Change SettingsModel::toggleMode(bool serverHasGrid) {
  bool grid = intValue("stream_mode").value_or(0) == int64_t(StreamMode::Grid);
  return setMode(grid ? StreamMode::Jpeg : StreamMode::Grid, serverHasGrid);
}

}  // namespace paprsek::client
