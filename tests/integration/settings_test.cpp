// Every settings change shows in the next frame rendered with it.

#include <gtest/gtest.h>

#include "harness.h"

namespace paprsek::test {
namespace {

using proto::SettingKey;
using proto::StatKey;

class SettingsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    client.sendSettings(quietSettings());
    client.sendCamera(sceneCamera(client, 1));
    auto f = client.nextFrame(Millis(5000));
    ASSERT_TRUE(f);
    first = *f;
  }
  std::optional<ReceivedFrame> change(std::vector<proto::SettingEntry> entries) {
    return frameForSettings(client, client.sendSettings(std::move(entries)));
  }

  ServerProcess server;
  ProbeClient client{clientOptions(server)};
  ReceivedFrame first;
};

TEST_F(SettingsTest, SizeChangeGivesFramesOfThatSize) {
  EXPECT_EQ(first.info.width, 160);
  EXPECT_EQ(first.info.height, 120);
  auto f = change({{SettingKey::Width, int64_t(200)}, {SettingKey::Height, int64_t(100)}});
  ASSERT_TRUE(f);
  EXPECT_EQ(f->info.width, 200);
  EXPECT_EQ(f->info.height, 100);
  Image8 image = decode(*f);
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 100);
  EXPECT_EQ(statInt(*f, StatKey::PrimaryRays), 200 * 100);
}

TEST_F(SettingsTest, ShadowsOffShowsInTheStatistics) {
  EXPECT_GT(statInt(first, StatKey::ShadowRays), 0);
  auto f = change({{SettingKey::Shadows, false}});
  ASSERT_TRUE(f);
  EXPECT_EQ(statInt(*f, StatKey::ShadowRays), 0);
  EXPECT_EQ(statInt(*f, StatKey::Shadows), 0);
  EXPECT_LT(psnr(decode(first), decode(*f)), 40);
}

TEST_F(SettingsTest, DepthShowsInTheStatistics) {
  EXPECT_EQ(statInt(first, StatKey::MaxDepth), 3);  // mirrors' own depth
  EXPECT_GT(statInt(first, StatKey::ReflectionRays), 0);
  auto none = change({{SettingKey::MaxDepth, int64_t(0)}});
  ASSERT_TRUE(none);
  EXPECT_EQ(statInt(*none, StatKey::ReflectionRays), 0);
  auto deep = change({{SettingKey::MaxDepth, int64_t(6)}});
  ASSERT_TRUE(deep);
  EXPECT_GT(statInt(*deep, StatKey::ReflectionRays), statInt(first, StatKey::ReflectionRays));
  auto scene = change({{SettingKey::MaxDepth, int64_t(-1)}});
  ASSERT_TRUE(scene);
  EXPECT_EQ(statInt(*scene, StatKey::MaxDepth), 3);
}

TEST_F(SettingsTest, SamplesPerAxisMultiplyPrimaryRays) {
  auto f = change({{SettingKey::SamplesPerAxis, int64_t(2)}});
  ASSERT_TRUE(f);
  EXPECT_EQ(statInt(*f, StatKey::PrimaryRays), 4 * 160 * 120);
  EXPECT_EQ(statInt(*f, StatKey::SamplesPerAxis), 2);
}

TEST_F(SettingsTest, JpegQualityShowsInBytes) {
  auto low = change({{SettingKey::JpegQuality, int64_t(10)}});
  auto high = change({{SettingKey::JpegQuality, int64_t(98)}});
  ASSERT_TRUE(low && high);
  EXPECT_EQ(statInt(*low, StatKey::JpegQuality), 10);
  EXPECT_EQ(statInt(*high, StatKey::JpegQuality), 98);
  EXPECT_LT(low->jpeg.size() * 2, high->jpeg.size());
}

TEST_F(SettingsTest, TexturesOffChangesTheTexturedScene) {
  client.selectScene(2);  // textured
  auto on = frameWhere(client, [](const ReceivedFrame& f) { return f.info.sceneIndex == 2; });
  auto off = change({{SettingKey::Textures, false}});
  ASSERT_TRUE(on && off);
  EXPECT_LT(psnr(decode(*on), decode(*off)), 30);
}

TEST_F(SettingsTest, EveryMessageIsAnsweredEvenWithoutAChange) {
  auto again = change({});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->info.width, 160);
}

}  // namespace
}  // namespace paprsek::test
