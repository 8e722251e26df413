// A still camera gets a full-quality, then an anti-aliased frame, then
// nothing; any change goes back to drafts at once.

#include <gtest/gtest.h>

#include "harness.h"

namespace paprsek::test {
namespace {

using proto::FrameKind;
using proto::SettingKey;
using proto::StatKey;

std::vector<proto::SettingEntry> refining(int delayMs) {
  auto s = quietSettings();
  s.back() = {SettingKey::Refinement, true};
  s.push_back({SettingKey::RefineDelayMs, int64_t(delayMs)});
  return s;
}

TEST(Refinement, StillCameraRefinesThenGoesQuiet) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  client.sendSettings(refining(300));
  client.sendCamera(sceneCamera(client, 1));

  auto draft = client.nextFrame(Millis(5000));
  ASSERT_TRUE(draft);
  EXPECT_EQ(draft->info.kind, FrameKind::Draft);
  auto refined = client.nextFrame(Millis(5000));
  ASSERT_TRUE(refined);
  EXPECT_EQ(refined->info.kind, FrameKind::Refined);
  EXPECT_GE(double(refined->receivedUs - draft->receivedUs) / 1000.0, 250.0);
  EXPECT_GE(statInt(*refined, StatKey::JpegQuality), 95);
  auto aa = client.nextFrame(Millis(5000));
  ASSERT_TRUE(aa);
  EXPECT_EQ(aa->info.kind, FrameKind::AntiAliased);
  EXPECT_GE(statInt(*aa, StatKey::SamplesPerAxis), 2);
  EXPECT_EQ(statInt(*aa, StatKey::PrimaryRays), 4 * 160 * 120);
  EXPECT_EQ(aa->info.cameraSequence, draft->info.cameraSequence);

  EXPECT_FALSE(client.nextFrame(Millis(700))) << "frames after the anti-aliased one";

  uint32_t moved = client.sendCamera(shiftedCamera(client, 1, 0.5f));
  auto next = client.nextFrame(Millis(250));  // well before the refinement delay
  ASSERT_TRUE(next);
  EXPECT_EQ(next->info.kind, FrameKind::Draft);
  EXPECT_EQ(next->info.cameraSequence, moved);
}

TEST(Refinement, ChangeDuringTheDelayRestartsIt) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  client.sendSettings(refining(400));
  client.sendCamera(sceneCamera(client, 1));
  ASSERT_TRUE(client.nextFrame(Millis(5000)));
  std::this_thread::sleep_for(Millis(250));
  client.sendCamera(shiftedCamera(client, 1, 0.2f));
  auto draft = client.nextFrame(Millis(2000));
  ASSERT_TRUE(draft);
  EXPECT_EQ(draft->info.kind, FrameKind::Draft);
  auto refined = client.nextFrame(Millis(5000));
  ASSERT_TRUE(refined);
  EXPECT_EQ(refined->info.kind, FrameKind::Refined);
  EXPECT_GE(double(refined->receivedUs - draft->receivedUs) / 1000.0, 350.0);
}

TEST(Refinement, OffKeepsTheDraft) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  client.sendSettings(quietSettings());  // refinement off
  client.sendCamera(sceneCamera(client, 1));
  auto draft = client.nextFrame(Millis(5000));
  ASSERT_TRUE(draft);
  EXPECT_EQ(draft->info.kind, FrameKind::Draft);
  EXPECT_FALSE(client.nextFrame(Millis(1000)));
}

}  // namespace
}  // namespace paprsek::test
