// Several clients at once: their own pictures, fair shares, and one that
// leaves mid-frame disturbs no one.

#include <gtest/gtest.h>

#include <thread>

#include "harness.h"

namespace paprsek::test {
namespace {

using proto::SettingKey;

TEST(MultiClient, EachGetsItsOwnCameraAndSize) {
  ServerProcess server;
  ProbeClient a(clientOptions(server)), b(clientOptions(server));
  a.sendSettings(quietSettings(160, 120));
  b.sendSettings(quietSettings(120, 90));
  uint32_t seqA = a.sendCamera(shiftedCamera(a, 1, -1.5f));
  uint32_t seqB = b.sendCamera(shiftedCamera(b, 1, 1.5f));
  auto fa = frameForCamera(a, seqA);
  auto fb = frameForCamera(b, seqB);
  ASSERT_TRUE(fa && fb);
  EXPECT_EQ(fa->info.width, 160);
  EXPECT_EQ(fb->info.width, 120);

  // B switches to A's size and camera: now B sees what A sees.
  b.sendSettings({{SettingKey::Width, int64_t(160)}, {SettingKey::Height, int64_t(120)}});
  uint32_t same = b.sendCamera(shiftedCamera(b, 1, -1.5f));
  auto fb2 = frameForCamera(b, same);
  ASSERT_TRUE(fb2);
  EXPECT_GE(psnr(decode(*fa), decode(*fb2)), 45);

  uint32_t other = b.sendCamera(shiftedCamera(b, 1, 1.5f));
  auto fb3 = frameForCamera(b, other);
  ASSERT_TRUE(fb3);
  EXPECT_LT(psnr(decode(*fa), decode(*fb3)), 30);
}

TEST(MultiClient, ClientsShareTheRenderThreadsFairly) {
  ServerProcess server;
  std::vector<std::unique_ptr<ProbeClient>> clients;
  for (int i = 0; i < 3; ++i) {
    clients.push_back(std::make_unique<ProbeClient>(clientOptions(server)));
    auto s = quietSettings();
    s[2] = {SettingKey::AnimationPaused, false};  // a new frame is always due
    clients.back()->sendSettings(s);
    clients.back()->sendCamera(shiftedCamera(*clients.back(), 1, float(i)));
  }
  std::vector<int> counts(clients.size(), 0);
  std::vector<std::thread> readers;
  auto until = std::chrono::steady_clock::now() + Millis(1500);
  for (size_t i = 0; i < clients.size(); ++i)
    readers.emplace_back([&, i] {
      while (std::chrono::steady_clock::now() < until)
        if (clients[i]->nextFrame(Millis(100))) ++counts[i];
    });
  for (auto& t : readers) t.join();
  int total = counts[0] + counts[1] + counts[2];
  ASSERT_GT(total, 30);
  for (int c : counts) EXPECT_GT(c, total / 5) << c << " of " << total;
}

TEST(MultiClient, ClientLeavingMidFrameDisturbsNoOne) {
  ServerProcess server;
  ProbeClient steady(clientOptions(server));
  steady.sendSettings(quietSettings());
  steady.sendCamera(sceneCamera(steady, 1));
  ASSERT_TRUE(steady.nextFrame(Millis(5000)));
  {
    // A frame of several seconds: 1920 x 1080 at 64 samples per pixel.
    ProbeClient heavy(clientOptions(server));
    heavy.sendSettings({{SettingKey::Width, int64_t(1920)},
                        {SettingKey::Height, int64_t(1080)},
                        {SettingKey::SamplesPerAxis, int64_t(8)},
                        {SettingKey::AnimationPaused, true}});
    heavy.sendCamera(sceneCamera(heavy, 1));
    std::this_thread::sleep_for(Millis(200));
  }  // gone without a Bye, its frame half done
  auto start = std::chrono::steady_clock::now();
  uint32_t seq = steady.sendCamera(shiftedCamera(steady, 1, 0.3f));
  auto f = frameForCamera(steady, seq);
  ASSERT_TRUE(f);
  EXPECT_LT(std::chrono::steady_clock::now() - start, Millis(1500));
  EXPECT_EQ(decode(*f).width, 160);
}

TEST(MultiClient, ClientThatStopsReadingIsBoundedByCredits) {
  ServerProcess server;
  probe::ClientOptions options = clientOptions(server);
  options.autoAck = false;
  ProbeClient lazy(options);
  auto s = quietSettings();
  s[2] = {SettingKey::AnimationPaused, false};
  lazy.sendSettings(s);
  lazy.sendCamera(sceneCamera(lazy, 1));
  int frames = 0;
  while (lazy.nextFrame(Millis(600))) ++frames;
  EXPECT_EQ(frames, proto::kFramesInFlight);  // then it waits for acks
  lazy.ack(2);
  EXPECT_TRUE(lazy.nextFrame(Millis(2000)));
}

}  // namespace
}  // namespace paprsek::test
