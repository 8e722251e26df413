// The client's settings model and the key actions on it.

#include "app/settings_model.h"

#include <gtest/gtest.h>

namespace paprsek::client {
namespace {

using proto::SettingEntry;
using proto::SettingKey;

std::vector<SettingEntry> entries(const Change& c) {
  auto* e = std::get_if<std::vector<SettingEntry>>(&c);
  return e ? *e : std::vector<SettingEntry>{};
}

std::string unavailable(const Change& c) {
  auto* u = std::get_if<Unavailable>(&c);
  return u ? u->text : "";
}

TEST(SettingsModel, MCyclesTheThesisGridSizesFromTheSessionDefault) {
  SettingsModel m;
  std::vector<std::pair<int64_t, int64_t>> seen;
  for (int i = 0; i < 5; ++i) {
    auto e = entries(m.cycleGrid());
    ASSERT_EQ(e.size(), 3u);
    EXPECT_EQ(e[2], (SettingEntry{SettingKey::Subsample, true}));
    seen.emplace_back(std::get<int64_t>(e[0].value), std::get<int64_t>(e[1].value));
    m.apply(e);
  }
  // The session starts at 80x60.
  std::vector<std::pair<int64_t, int64_t>> expected{
      {160, 120}, {20, 15}, {40, 30}, {80, 60}, {160, 120}};
  EXPECT_EQ(seen, expected);
}

TEST(SettingsModel, DepthStepsStayInTheProtocolsRange) {
  SettingsModel m;
  const int64_t start = proto::SessionSettings{}.gridDepth;
  EXPECT_EQ(entries(m.stepDepth(+1))[0].value, proto::Value(start + 1));
  const proto::SettingInfo* depth = proto::findSetting("grid_depth");
  ASSERT_NE(depth, nullptr);
  for (int i = 0; i < 40; ++i) m.apply(entries(m.stepDepth(-1)));
  EXPECT_EQ(m.intValue("grid_depth"), int64_t(depth->min));
  for (int i = 0; i < 40; ++i) m.apply(entries(m.stepDepth(+1)));
  EXPECT_EQ(m.intValue("grid_depth"), int64_t(depth->max));
}

TEST(SettingsModel, TogglesFlipTheKnownValue) {
  SettingsModel m;
  auto t = entries(m.toggle("textures"));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0], (SettingEntry{SettingKey::Textures, false}));
  m.apply(t);
  EXPECT_EQ(entries(m.toggle("textures"))[0].value, proto::Value(true));
  EXPECT_EQ(unavailable(m.toggle("warp_drive")),
            "warp_drive is not available: this protocol version has no 'warp_drive' setting");
}

TEST(SettingsModel, GridModeNeedsAServerThatOffersIt) {
  SettingsModel m;
  EXPECT_EQ(unavailable(m.toggleMode(false)),
            "grid mode is not available from this server yet (it streams JPEG only)");
  auto grid = entries(m.toggleMode(true));
  ASSERT_EQ(grid.size(), 1u);
  EXPECT_EQ(grid[0], (SettingEntry{SettingKey::StreamMode, int64_t(1)}));
}

TEST(SettingsModel, UndoRestoresWhatARefusedChangeReplaced) {
  SettingsModel m;
  std::vector<SettingEntry> change{{SettingKey::StreamMode, int64_t(1)},
                                   {SettingKey::JpegQuality, int64_t(50)}};
  m.apply(change);
  EXPECT_EQ(m.intValue("jpeg_quality"), 50);
  m.undo(change);
  EXPECT_EQ(m.intValue("stream_mode"), 0);
  EXPECT_EQ(m.intValue("jpeg_quality"), 85);
}

TEST(SettingsModel, KnowsTheSessionDefaultOfEverySettingTheProtocolCarries) {
  SettingsModel m;
  for (const proto::SettingInfo& info : proto::settingTable())
    EXPECT_EQ(m.values().count(uint16_t(info.key)), info.key == SettingKey::AnimationTime ? 0u : 1u)
        << info.name;
  EXPECT_TRUE(m.boolValue("precompute", false));
  EXPECT_TRUE(m.boolValue("eye_at_origin", false));
  EXPECT_TRUE(m.boolValue("screen_bounds", false));
  EXPECT_TRUE(m.boolValue("shadow_volumes", false));
  EXPECT_FALSE(m.boolValue("shadow_cache", true));
  EXPECT_EQ(m.intValue("max_depth"), -1);
}

}  // namespace
}  // namespace paprsek::client
