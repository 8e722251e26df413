// Animation time and pause; scene switches.

#include <gtest/gtest.h>

#include "harness.h"

namespace paprsek::test {
namespace {

using proto::SettingKey;

TEST(Animation, PausedTimeIsRenderedAndEchoed) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  client.sendSettings(quietSettings());
  client.sendCamera(sceneCamera(client, 1));
  auto atZero = client.nextFrame(Millis(5000));
  ASSERT_TRUE(atZero);
  EXPECT_EQ(atZero->info.animationTime, 0.0);

  uint32_t seq = client.sendSettings({{SettingKey::AnimationTime, 5.0}});
  auto atFive = frameForSettings(client, seq);
  ASSERT_TRUE(atFive);
  EXPECT_EQ(atFive->info.animationTime, 5.0);
  EXPECT_LT(psnr(decode(*atZero), decode(*atFive)), 35);  // the chrome ball has moved
  EXPECT_FALSE(client.nextFrame(Millis(500))) << "paused: nothing new to show";
}

TEST(Animation, RunningClockKeepsFramesComing) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  auto settings = quietSettings();
  settings[2] = {SettingKey::AnimationPaused, false};
  settings[3] = {SettingKey::AnimationTime, 10.0};
  client.sendSettings(settings);
  client.sendCamera(sceneCamera(client, 1));
  double last = 0;
  uint32_t lastNumber = 0;
  for (int i = 0; i < 5; ++i) {
    auto f = client.nextFrame(Millis(5000));
    ASSERT_TRUE(f);
    EXPECT_GE(f->info.animationTime, 10.0);
    EXPECT_GT(f->info.animationTime, last) << "frame " << f->info.number << " after " << lastNumber;
    last = f->info.animationTime;
    lastNumber = f->info.number;
  }
  uint32_t seq = client.sendSettings({{SettingKey::AnimationPaused, true}});
  auto paused = frameForSettings(client, seq);
  ASSERT_TRUE(paused);
  EXPECT_FALSE(client.nextFrame(Millis(500)));
}

TEST(Scenes, SwitchShowsTheOtherScene) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  client.sendSettings(quietSettings());
  client.sendCamera(sceneCamera(client, 1));
  auto mirrors = client.nextFrame(Millis(5000));
  ASSERT_TRUE(mirrors);
  EXPECT_EQ(mirrors->info.sceneIndex, 1);

  client.selectScene(0);
  client.sendCamera(sceneCamera(client, 0));
  auto spheres = frameWhere(client, [](const ReceivedFrame& f) { return f.info.sceneIndex == 0; });
  ASSERT_TRUE(spheres);
  EXPECT_LT(psnr(decode(*mirrors), decode(*spheres)), 20);
}

TEST(Scenes, IndexOutOfRangeIsAnError) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  client.selectScene(99);
  auto e = errorThenClose(client.connection());
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, proto::ErrorCode::InvalidValue);
  EXPECT_NE(e->text.find("SelectScene: scene 99 out of range"), std::string::npos);
}

}  // namespace
}  // namespace paprsek::test
