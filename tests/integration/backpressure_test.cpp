// Issue 7's back-pressure: a client that stops reading never makes the
// server buffer without bound, and is dropped; a flood of connections past
// --max-clients is refused with an Error. Other sessions carry on.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <thread>

#include "harness.h"

namespace paprsek::test {
namespace {

using Clock = std::chrono::steady_clock;
using proto::ErrorCode;
using proto::SettingKey;

void stream(ProbeClient& c, float dx) {
  auto s = quietSettings();
  s[2] = {SettingKey::AnimationPaused, false};  // always a new frame due
  c.sendSettings(s);
  c.sendCamera(shiftedCamera(c, 1, dx));
}

/// Floods pings and cameras without reading until the server hangs up (or
/// `limit` passes); meanwhile records the server's largest resident size.
bool floodUntilDropped(ProbeClient& lazy, pid_t server, Millis limit, long& peakKiB) {
  std::vector<uint8_t> batch;
  for (int i = 0; i < 1000; ++i) {
    auto m = proto::encode(proto::Ping{uint64_t(i)});
    batch.insert(batch.end(), m.begin(), m.end());
  }
  auto until = Clock::now() + limit;
  try {
    while (Clock::now() < until) {
      lazy.connection().send(batch);
      lazy.sendCamera(shiftedCamera(lazy, 1, 0.01f * float(peakKiB % 7)));
      peakKiB = std::max(peakKiB, residentKiB(server));
    }
  } catch (const probe::ConnectionError&) {
    return true;  // the server closed: our sends fail
  }
  return false;
}

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define PAPRSEK_SANITIZED 1
#endif
#elif defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define PAPRSEK_SANITIZED 1
#endif

/// Growth of the server's memory that still counts as flat.
long flatKiB() {
#ifdef PAPRSEK_SANITIZED
  return 128 * 1024;  // shadow memory and ASan's quarantine of freed blocks
#else
  return 32 * 1024;
#endif
}

/// A server whose ASan quarantine (if any) is small, so that its resident
/// memory shows what it actually holds.
std::unique_ptr<ServerProcess> serverWithSmallQuarantine(const std::vector<std::string>& args) {
  const char* old = std::getenv("ASAN_OPTIONS");
  std::string saved = old ? old : "";
  setenv("ASAN_OPTIONS", (saved + ":quarantine_size_mb=16").c_str(), 1);
  auto server = std::make_unique<ServerProcess>(args);
  setenv("ASAN_OPTIONS", saved.c_str(), 1);
  return server;
}

TEST(Backpressure, SlowReaderIsDroppedWithServerMemoryFlatAndOthersUnaffected) {
  auto serverProcess =
      serverWithSmallQuarantine({"--write-timeout", "1000", "--send-buffer", "65536"});
  ServerProcess& server = *serverProcess;
  ProbeClient bystander(clientOptions(server));
  stream(bystander, 0);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(bystander.nextFrame(Millis(3000)));
  long before = residentKiB(server.process().pid());
  ASSERT_GT(before, 0);

  probe::ClientOptions o = clientOptions(server);
  o.autoAck = false;
  o.receiveBuffer = 4096;
  ProbeClient lazy(o);
  stream(lazy, 1);
  long peak = before;
  auto start = Clock::now();
  std::atomic<bool> flooding{true};
  int framesMeanwhile = 0;
  std::thread watcher([&] {
    while (flooding)
      if (bystander.nextFrame(Millis(500))) ++framesMeanwhile;
  });
  bool dropped = floodUntilDropped(lazy, server.process().pid(), Millis(15000), peak);
  flooding = false;
  watcher.join();
  EXPECT_GT(framesMeanwhile, 0) << "the bystander's stream stalled during the flood";
  EXPECT_TRUE(dropped) << "the server kept a client that does not read";
  EXPECT_LT(Clock::now() - start, Millis(12000));
  EXPECT_LT(peak - before, flatKiB()) << "server grew from " << before << " KiB to " << peak;

  // The bystander kept its stream throughout, and still has it.
  auto f = bystander.nextFrame(Millis(3000));
  ASSERT_TRUE(f);
  EXPECT_EQ(f->info.width, 160);
  long after = residentKiB(server.process().pid());
  EXPECT_LT(after - before, flatKiB()) << before << " KiB then " << after;
}

TEST(Backpressure, FloodPastMaxClientsIsRefusedAndSessionsCarryOn) {
  constexpr int kMax = 4;
  ServerProcess server({"--max-clients", std::to_string(kMax)});
  std::vector<std::unique_ptr<ProbeClient>> served;
  for (int i = 0; i < kMax; ++i) {
    served.push_back(std::make_unique<ProbeClient>(clientOptions(server)));
    stream(*served.back(), float(i));
  }
  for (auto& c : served) ASSERT_TRUE(c->nextFrame(Millis(5000)));

  // Max-clients + 20 at once: each extra gets ServerFull and is closed.
  std::vector<std::unique_ptr<probe::Connection>> extras;
  for (int i = 0; i < 20 + kMax; ++i) {
    extras.push_back(std::make_unique<probe::Connection>("127.0.0.1", server.port(), Millis(2000)));
    extras.back()->send(proto::encode(proto::Hello{}));
  }
  int refused = 0;
  for (auto& c : extras) {
    auto e = errorThenClose(*c);
    if (!e) continue;
    EXPECT_EQ(e->code, ErrorCode::ServerFull) << e->text;
    EXPECT_EQ(e->text, "server full: no more clients accepted (--max-clients)");
    ++refused;
  }
  EXPECT_EQ(refused, 20 + kMax);
  for (auto& c : served) {
    auto f = c->nextFrame(Millis(3000));
    ASSERT_TRUE(f) << "a served client stalled during the flood";
    EXPECT_EQ(f->info.width, 160);
  }
}

}  // namespace
}  // namespace paprsek::test
