#pragma once
// Settings on the wire: a list of (u16 key, typed value) pairs, so the set
// can grow without a new message. A SetSettings message carries only the
// keys that change; the server keeps the rest. Unknown keys, wrong types
// and out-of-range values are rejected naming the key.
//
// A new setting is one SettingKey, one SessionSettings field and one row of
// the table in settings_table.cpp (its name, type, range and how it is
// applied); the server maps the field onto the renderer in
// server/net/wire_convert.cpp.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/value.h"

namespace paprsek::proto {

enum class SettingKey : uint16_t {
  // renderer (0x0001-0x00ff): the frame
  Width = 0x0001,
  Height = 0x0002,
  MaxDepth = 0x0003,  // -1: the scene's own depth
  SamplesPerAxis = 0x0004,
  Shadows = 0x0005,
  Textures = 0x0006,
  Scale = 0x0007,  // pixel size: 1, 2 or 4
  // renderer: the tracer and its techniques (thesis 3.1)
  Tracer = 0x0010,  // TracerKind
  Accel = 0x0011,   // AccelKind
  PacketWidth = 0x0012,
  ShadowCache = 0x0013,
  ShadowVolumes = 0x0014,
  Precompute = 0x0015,
  EyeAtOrigin = 0x0016,
  ScreenBounds = 0x0017,
  LightBuffers = 0x0018,
  // renderer: adaptive subsampling (thesis 3.2.1)
  Subsample = 0x0020,
  GridWidth = 0x0021,
  GridHeight = 0x0022,
  GridDepth = 0x0023,
  Fill = 0x0024,  // UniformFill
  Edge = 0x0025,  // EdgeFill
  EdgeCornerObjectsOnly = 0x0026,
  Contrast = 0x0027,
  EdgeContrast = 0x0028,
  // stream (0x0100-0x01ff)
  StreamMode = 0x0100,
  JpegQuality = 0x0101,
  Refinement = 0x0102,
  RefineDelayMs = 0x0103,
  // animation (0x0200-0x02ff)
  AnimationTime = 0x0200,  // an action: sets the session's animation clock
  AnimationPaused = 0x0201,
};

// Named values travel as ints: the position of the name in the table row.
enum class StreamMode : int64_t { Jpeg = 0, Grid = 1 };
enum class TracerKind : int64_t { Reference = 0, Fast = 1 };
enum class AccelKind : int64_t { Bvh = 0, KdTree = 1 };
enum class UniformFill : int64_t { Exact = 0, Interpolate = 1 };
enum class EdgeFill : int64_t { Trace = 0, Fill = 1 };

/// Everything a client can set, with the defaults a new session starts
/// from (the renderer's own defaults).
struct SessionSettings {
  int width = 640;
  int height = 480;
  std::optional<int> maxDepth;  // nothing: the scene's
  int samplesPerAxis = 1;
  bool shadows = true;
  bool textures = true;
  int scale = 1;

  TracerKind tracer = TracerKind::Fast;
  AccelKind accel = AccelKind::Bvh;
  int packetWidth = 16;
  bool shadowCache = false;
  bool shadowVolumes = true;
  bool precompute = true;
  bool eyeAtOrigin = true;
  bool screenBounds = true;
  bool lightBuffers = true;

  bool subsample = false;
  int gridWidth = 80;
  int gridHeight = 60;
  int gridDepth = 1;  // as paprsek::SubsampleSettings::depth
  UniformFill fill = UniformFill::Interpolate;
  EdgeFill edge = EdgeFill::Trace;
  bool edgeCornerObjectsOnly = false;
  double contrast = 0.1;
  double edgeContrast = 0.2;  // as paprsek::SubsampleSettings::edgeContrast

  StreamMode streamMode = StreamMode::Jpeg;
  int jpegQuality = 85;
  bool refinement = true;
  int refineDelayMs = 500;
  bool animationPaused = false;

  bool operator==(const SessionSettings&) const = default;
};

struct SettingEntry {
  SettingKey key;
  Value value;
  bool operator==(const SettingEntry&) const = default;
};

struct SettingInfo {
  SettingKey key;
  std::string_view name;  // snake_case, as the probe and docs spell it
  ValueType type;
  double min, max;  // inclusive range for int and float values
  /// Int settings with named values: value i is names[i] (min 0, max
  /// names.size() - 1); the text form accepts the names.
  std::span<const std::string_view> names;
  /// Int settings limited to a few values (e.g. packet width 1, 4, 8, 16).
  std::span<const int64_t> allowed;
  /// Stores a validated value into the session's settings (nothing for
  /// actions such as animation_time, which are not state).
  void (*apply)(SessionSettings&, const Value&);
  /// The setting's value in the session's settings, as it travels;
  /// nothing for actions.
  std::optional<Value> (*read)(const SessionSettings&);
};

std::span<const SettingInfo> settingTable();
const SettingInfo* findSetting(uint16_t key);
const SettingInfo* findSetting(std::string_view name);

/// Why `value` is wrong for `key`'s table entry; nothing when it fits.
std::optional<std::string> settingError(const SettingInfo& info, const Value& value);

/// Applies one validated entry; AnimationTime is not state and is ignored.
void applySetting(SessionSettings& s, const SettingEntry& e);

void writeSettingEntry(WireWriter& w, const SettingEntry& e);
/// Reads and validates one entry (InvalidValue naming the key).
SettingEntry readSettingEntry(WireReader& r);

/// Parses "name=value" as the probe's command line spells it (true/false,
/// integers, decimals, and the names of named values such as
/// stream_mode=grid or accel=kdtree). Throws std::invalid_argument naming
/// the setting.
SettingEntry parseSettingText(std::string_view text);

}  // namespace paprsek::proto
