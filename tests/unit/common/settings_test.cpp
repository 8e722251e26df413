#include <gtest/gtest.h>

#include <cmath>

#include "protocol/codec.h"

namespace paprsek::proto {
namespace {

std::span<const uint8_t> payloadOf(const std::vector<uint8_t>& m) {
  return std::span<const uint8_t>(m).subspan(kHeaderSize);
}

/// The error text for a SetSettings payload, or "" when it decodes.
std::string settingsError(std::span<const uint8_t> payload, ErrorCode* code = nullptr) {
  try {
    decodeClientMessage(MessageType::SetSettings, payload);
  } catch (const ProtocolError& e) {
    if (code) *code = e.code();
    return e.what();
  }
  return "";
}

std::string entriesError(std::vector<SettingEntry> entries, ErrorCode* code = nullptr) {
  return settingsError(payloadOf(encode(SetSettings{1, std::move(entries)})), code);
}

/// A payload with one raw entry: key, value type tag, then value bytes.
std::vector<uint8_t> rawEntry(uint16_t key, uint8_t tag, std::vector<uint8_t> value) {
  std::vector<uint8_t> p;
  WireWriter w(p);
  w.u32(1);
  w.u16(1);
  w.u16(key);
  w.u8(tag);
  w.bytes(value);
  return p;
}

TEST(Settings, EveryKeyHasAUniqueNameAndValue) {
  auto table = settingTable();
  for (size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(findSetting(uint16_t(table[i].key)), &table[i]);
    EXPECT_EQ(findSetting(table[i].name), &table[i]);
    for (size_t j = i + 1; j < table.size(); ++j) EXPECT_NE(table[i].key, table[j].key);
  }
}

TEST(Settings, UnknownKeyIsRefusedNamingIt) {
  ErrorCode code{};
  EXPECT_EQ(settingsError(rawEntry(0x0042, 2, std::vector<uint8_t>(8, 0)), &code),
            "SetSettings: unknown setting key 0x42");
  EXPECT_EQ(code, ErrorCode::InvalidValue);
}

TEST(Settings, WrongTypeIsRefused) {
  EXPECT_EQ(entriesError({{SettingKey::Width, true}}),
            "SetSettings: width: expected a int, got a bool");
  EXPECT_EQ(entriesError({{SettingKey::Shadows, int64_t(1)}}),
            "SetSettings: shadows: expected a bool, got a int");
}

TEST(Settings, UnknownValueTypeIsRefused) {
  EXPECT_NE(
      settingsError(rawEntry(uint16_t(SettingKey::Width), 9, {})).find("unknown value type 9"),
      std::string::npos);
}

TEST(Settings, SizeZeroAndOverTheCapAreRefused) {
  EXPECT_EQ(entriesError({{SettingKey::Width, int64_t(0)}}),
            "SetSettings: width: expected 1..4096, got 0");
  EXPECT_EQ(entriesError({{SettingKey::Height, int64_t(4097)}}),
            "SetSettings: height: expected 1..4096, got 4097");
  EXPECT_EQ(entriesError({{SettingKey::Width, int64_t(-1)}}),
            "SetSettings: width: expected 1..4096, got -1");
  EXPECT_EQ(entriesError({{SettingKey::Width, int64_t(4096)}}), "");
}

TEST(Settings, BadEnumIsRefused) {
  EXPECT_EQ(entriesError({{SettingKey::StreamMode, int64_t(7)}}),
            "SetSettings: stream_mode: expected 0..1 (jpeg, grid), got 7");
  EXPECT_EQ(entriesError({{SettingKey::Accel, int64_t(2)}}),
            "SetSettings: accel: expected 0..1 (bvh, kdtree), got 2");
  EXPECT_EQ(entriesError({{SettingKey::Fill, int64_t(-1)}}),
            "SetSettings: fill: expected 0..1 (exact, interpolate), got -1");
}

TEST(Settings, ValuesOutsideTheirFewAreRefused) {
  EXPECT_EQ(entriesError({{SettingKey::PacketWidth, int64_t(3)}}),
            "SetSettings: packet_width: expected one of 1, 4, 8, 16, got 3");
  EXPECT_EQ(entriesError({{SettingKey::Scale, int64_t(3)}}),
            "SetSettings: scale: expected one of 1, 2, 4, got 3");
  EXPECT_NE(entriesError({{SettingKey::Scale, int64_t(8)}}), "");
  for (int64_t w : {1, 4, 8, 16}) EXPECT_EQ(entriesError({{SettingKey::PacketWidth, w}}), "");
  for (int64_t s : {1, 2, 4}) EXPECT_EQ(entriesError({{SettingKey::Scale, s}}), "");
}

TEST(Settings, SubsamplingRanges) {
  EXPECT_EQ(entriesError({{SettingKey::GridWidth, int64_t(0)}}),
            "SetSettings: grid_width: expected 1..2048, got 0");
  EXPECT_NE(entriesError({{SettingKey::GridHeight, int64_t(2049)}}), "");
  EXPECT_NE(entriesError({{SettingKey::GridDepth, int64_t(13)}}), "");
  EXPECT_EQ(entriesError({{SettingKey::GridDepth, int64_t(0)}}), "");
  EXPECT_EQ(entriesError({{SettingKey::Contrast, 1.5}}),
            "SetSettings: contrast: expected 0..1, got 1.5");
  EXPECT_NE(entriesError({{SettingKey::Contrast, -0.1}}), "");
  EXPECT_EQ(entriesError({{SettingKey::Contrast, 0.0}}), "");
  EXPECT_EQ(entriesError({{SettingKey::Contrast, int64_t(1)}}),
            "SetSettings: contrast: expected a float, got a int");
}

TEST(Settings, EveryKeyRoundTripsAtBothEndsOfItsRange) {
  for (const SettingInfo& info : settingTable()) {
    std::vector<Value> values;
    if (info.type == ValueType::Bool) values = {false, true};
    if (info.type == ValueType::Int) values = {int64_t(info.min), int64_t(info.max)};
    if (info.type == ValueType::Float) values = {info.min, info.max};
    for (const Value& v : values) {
      SetSettings m{7, {{info.key, v}}};
      auto decoded = decodeClientMessage(MessageType::SetSettings, payloadOf(encode(m)));
      EXPECT_EQ(std::get<SetSettings>(decoded), m) << info.name;
    }
  }
}

TEST(Settings, OtherRanges) {
  EXPECT_NE(entriesError({{SettingKey::MaxDepth, int64_t(17)}}), "");
  EXPECT_EQ(entriesError({{SettingKey::MaxDepth, int64_t(-1)}}), "");  // the scene's
  EXPECT_NE(entriesError({{SettingKey::SamplesPerAxis, int64_t(0)}}), "");
  EXPECT_NE(entriesError({{SettingKey::JpegQuality, int64_t(101)}}), "");
  EXPECT_NE(entriesError({{SettingKey::RefineDelayMs, int64_t(-1)}}), "");
  EXPECT_NE(entriesError({{SettingKey::AnimationTime, 2e9}}), "");
}

TEST(Settings, NonFiniteFloatIsRefused) {
  std::vector<uint8_t> nan(8);
  uint64_t bits = std::bit_cast<uint64_t>(std::nan(""));
  for (int i = 0; i < 8; ++i) nan[size_t(i)] = uint8_t(bits >> (8 * i));
  EXPECT_EQ(settingsError(rawEntry(uint16_t(SettingKey::AnimationTime), 3, nan)),
            "SetSettings: animation_time: not a finite number");
}

TEST(Settings, BoolOtherThanZeroOrOneIsRefused) {
  EXPECT_NE(settingsError(rawEntry(uint16_t(SettingKey::Shadows), 1, {2})), "");
}

TEST(Settings, RepeatedKeyIsRefused) {
  EXPECT_EQ(entriesError({{SettingKey::Width, int64_t(10)}, {SettingKey::Width, int64_t(20)}}),
            "SetSettings: width given more than once");
}

TEST(Settings, TooManyEntriesAreRefusedBeforeReadingThem) {
  std::vector<uint8_t> p;
  WireWriter w(p);
  w.u32(1);
  w.u16(uint16_t(kMaxSettingsPerMessage + 1));
  ErrorCode code{};
  EXPECT_NE(settingsError(p, &code), "");
  EXPECT_EQ(code, ErrorCode::Malformed);
}

TEST(Settings, EmptyListIsValid) { EXPECT_EQ(entriesError({}), ""); }

TEST(Settings, ApplyChangesOnlyTheGivenKeys) {
  SessionSettings s;
  applySetting(s, {SettingKey::Width, int64_t(320)});
  applySetting(s, {SettingKey::Shadows, false});
  applySetting(s, {SettingKey::MaxDepth, int64_t(2)});
  applySetting(s, {SettingKey::StreamMode, int64_t(0)});
  EXPECT_EQ(s.width, 320);
  EXPECT_FALSE(s.shadows);
  EXPECT_EQ(s.maxDepth, 2);
  EXPECT_EQ(s.height, SessionSettings{}.height);
  applySetting(s, {SettingKey::MaxDepth, int64_t(-1)});
  EXPECT_FALSE(s.maxDepth);
}

TEST(Settings, ApplyReachesEveryRendererTechnique) {
  SessionSettings s;
  for (const char* text :
       {"scale=2", "tracer=reference", "accel=kdtree", "packet_width=4", "shadow_cache=on",
        "shadow_volumes=off", "precompute=off", "eye_at_origin=off", "screen_bounds=off",
        "light_buffers=off", "subsample=on", "grid_width=40", "grid_height=30", "grid_depth=3",
        "fill=exact", "edge=fill", "edge_corner_objects_only=true", "contrast=0.25",
        "stream_mode=grid"})
    applySetting(s, parseSettingText(text));
  EXPECT_EQ(s.scale, 2);
  EXPECT_EQ(s.tracer, TracerKind::Reference);
  EXPECT_EQ(s.accel, AccelKind::KdTree);
  EXPECT_EQ(s.packetWidth, 4);
  EXPECT_TRUE(s.shadowCache);
  EXPECT_FALSE(s.shadowVolumes);
  EXPECT_FALSE(s.precompute);
  EXPECT_FALSE(s.eyeAtOrigin);
  EXPECT_FALSE(s.screenBounds);
  EXPECT_FALSE(s.lightBuffers);
  EXPECT_TRUE(s.subsample);
  EXPECT_EQ(s.gridWidth, 40);
  EXPECT_EQ(s.gridHeight, 30);
  EXPECT_EQ(s.gridDepth, 3);
  EXPECT_EQ(s.fill, UniformFill::Exact);
  EXPECT_EQ(s.edge, EdgeFill::Fill);
  EXPECT_TRUE(s.edgeCornerObjectsOnly);
  EXPECT_DOUBLE_EQ(s.contrast, 0.25);
  EXPECT_EQ(s.streamMode, StreamMode::Grid);
  EXPECT_EQ(s.width, SessionSettings{}.width);  // untouched
}

TEST(Settings, AnimationTimeIsAnActionNotState) {
  SessionSettings s;
  applySetting(s, {SettingKey::AnimationTime, 3.0});
  EXPECT_EQ(s, SessionSettings{});
  EXPECT_FALSE(findSetting(uint16_t(SettingKey::AnimationTime))->read(s));
}

TEST(Settings, EveryStateSettingReadsBackWhatWasApplied) {
  for (const SettingInfo& info : settingTable()) {
    if (info.key == SettingKey::AnimationTime) continue;
    std::vector<Value> values;
    if (info.type == ValueType::Bool) values = {false, true};
    if (info.type == ValueType::Int) values = {int64_t(info.min), int64_t(info.max)};
    if (info.type == ValueType::Float) values = {info.min, info.max};
    for (const Value& v : values) {
      SessionSettings s;
      info.apply(s, v);
      EXPECT_EQ(info.read(s), v) << info.name;
    }
  }
  EXPECT_EQ(findSetting("max_depth")->read(SessionSettings{}), Value(int64_t(-1)));  // the scene's
}

TEST(Settings, ParseText) {
  EXPECT_EQ(parseSettingText("width=320"), (SettingEntry{SettingKey::Width, int64_t(320)}));
  EXPECT_EQ(parseSettingText("shadows=off"), (SettingEntry{SettingKey::Shadows, false}));
  EXPECT_EQ(parseSettingText("stream_mode=jpeg"),
            (SettingEntry{SettingKey::StreamMode, int64_t(0)}));
  EXPECT_EQ(parseSettingText("animation_time=2.5"), (SettingEntry{SettingKey::AnimationTime, 2.5}));
  EXPECT_EQ(parseSettingText("stream_mode=grid"),
            (SettingEntry{SettingKey::StreamMode, int64_t(1)}));
  EXPECT_EQ(parseSettingText("accel=kdtree"), (SettingEntry{SettingKey::Accel, int64_t(1)}));
  EXPECT_EQ(parseSettingText("accel=0"), (SettingEntry{SettingKey::Accel, int64_t(0)}));
  EXPECT_EQ(parseSettingText("tracer=reference"), (SettingEntry{SettingKey::Tracer, int64_t(0)}));
  EXPECT_EQ(parseSettingText("edge=trace"), (SettingEntry{SettingKey::Edge, int64_t(0)}));
  EXPECT_EQ(parseSettingText("packet_width=8"),
            (SettingEntry{SettingKey::PacketWidth, int64_t(8)}));
  EXPECT_THROW(parseSettingText("width"), std::invalid_argument);
  EXPECT_THROW(parseSettingText("colour=red"), std::invalid_argument);
  EXPECT_THROW(parseSettingText("width=wide"), std::invalid_argument);
  EXPECT_THROW(parseSettingText("width=0"), std::invalid_argument);
  EXPECT_THROW(parseSettingText("shadows=maybe"), std::invalid_argument);
  EXPECT_THROW(parseSettingText("packet_width=5"), std::invalid_argument);
}

TEST(Settings, UnknownNameOfANamedValueListsTheNames) {
  try {
    parseSettingText("accel=octree");
    FAIL() << "accepted accel=octree";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "accel: 'octree' is not 0..1 (bvh, kdtree) nor an integer");
  }
}

TEST(Settings, CountOfAllOnesIsRefusedBeforeReadingEntries) {
  std::vector<uint8_t> p;
  WireWriter w(p);
  w.u32(1);
  w.u16(0xFFFF);
  ErrorCode code{};
  EXPECT_EQ(settingsError(p, &code), "SetSettings: 65535 entries over the limit of 64");
  EXPECT_EQ(code, ErrorCode::Malformed);
}

}  // namespace
}  // namespace paprsek::proto
