#pragma once
// Settings on the wire: a list of (u16 key, typed value) pairs, so the set
// can grow without a new message. A SetSettings message carries only the
// keys that change; the server keeps the rest. Unknown keys, wrong types
// and out-of-range values are rejected naming the key.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/value.h"

namespace paprsek::proto {

enum class SettingKey : uint16_t {
  // renderer (0x0001-0x00ff; the rest of the range is kept for the grid
  // size, subdivision depth, fill and edge modes, contrast threshold,
  // acceleration structure, packet width, shadow cache... as they land)
  Width = 0x0001,
  Height = 0x0002,
  MaxDepth = 0x0003,  // -1: the scene's own depth
  SamplesPerAxis = 0x0004,
  Shadows = 0x0005,
  Textures = 0x0006,
  // stream (0x0100-0x01ff)
  StreamMode = 0x0100,
  JpegQuality = 0x0101,
  Refinement = 0x0102,
  RefineDelayMs = 0x0103,
  // animation (0x0200-0x02ff)
  AnimationTime = 0x0200,  // an action: sets the session's animation clock
  AnimationPaused = 0x0201,
};

enum class StreamMode : int64_t { Jpeg = 0, Grid = 1 };

struct SettingInfo {
  SettingKey key;
  std::string_view name;  // snake_case, as the probe and docs spell it
  ValueType type;
  double min, max;  // inclusive range for int and float values
};

std::span<const SettingInfo> settingTable();
const SettingInfo* findSetting(uint16_t key);
const SettingInfo* findSetting(std::string_view name);

struct SettingEntry {
  SettingKey key;
  Value value;
  bool operator==(const SettingEntry&) const = default;
};

/// Why `value` is wrong for `key`'s table entry; nothing when it fits.
std::optional<std::string> settingError(const SettingInfo& info, const Value& value);

/// Everything a client can set, with the defaults a new session starts from.
struct SessionSettings {
  int width = 640;
  int height = 480;
  std::optional<int> maxDepth;  // nothing: the scene's
  int samplesPerAxis = 1;
  bool shadows = true;
  bool textures = true;
  StreamMode streamMode = StreamMode::Jpeg;
  int jpegQuality = 85;
  bool refinement = true;
  int refineDelayMs = 500;
  bool animationPaused = false;

  bool operator==(const SessionSettings&) const = default;
};

/// Applies one validated entry; AnimationTime is not state and is ignored.
void applySetting(SessionSettings& s, const SettingEntry& e);

void writeSettingEntry(WireWriter& w, const SettingEntry& e);
/// Reads and validates one entry (InvalidValue naming the key).
SettingEntry readSettingEntry(WireReader& r);

/// Parses "name=value" as the probe's command line spells it (true/false,
/// integers, decimals; stream_mode also jpeg/grid). Throws
/// std::invalid_argument naming the setting.
SettingEntry parseSettingText(std::string_view text);

}  // namespace paprsek::proto
