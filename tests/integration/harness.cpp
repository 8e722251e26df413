#include "harness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace paprsek::test {

using proto::SettingEntry;
using proto::SettingKey;

probe::ClientOptions clientOptions(const ServerProcess& server) {
  probe::ClientOptions o;
  o.port = server.port();
  o.name = "integration-test";
  return o;
}

std::vector<SettingEntry> quietSettings(int width, int height) {
  return {{SettingKey::Width, int64_t(width)},
          {SettingKey::Height, int64_t(height)},
          {SettingKey::AnimationPaused, true},
          {SettingKey::AnimationTime, 0.0},
          {SettingKey::Refinement, false}};
}

proto::WireCamera sceneCamera(const ProbeClient& client, size_t scene) {
  return client.welcome().scenes.at(scene).camera;
}

proto::WireCamera shiftedCamera(const ProbeClient& client, size_t scene, float dx) {
  proto::WireCamera c = sceneCamera(client, scene);
  c.eye[0] += dx;
  return c;
}

std::optional<ReceivedFrame> frameWhere(ProbeClient& client,
                                        const std::function<bool(const ReceivedFrame&)>& want,
                                        Millis timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    auto left = std::chrono::duration_cast<Millis>(deadline - std::chrono::steady_clock::now());
    auto f = client.nextFrame(left);
    if (f && want(*f)) return f;
  }
  ADD_FAILURE() << "no matching frame within " << timeout.count() << " ms";
  return std::nullopt;
}

std::optional<ReceivedFrame> frameForSettings(ProbeClient& client, uint32_t sequence) {
  return frameWhere(client,
                    [&](const ReceivedFrame& f) { return f.info.settingsSequence == sequence; });
}

std::optional<ReceivedFrame> frameForCamera(ProbeClient& client, uint32_t sequence) {
  return frameWhere(client,
                    [&](const ReceivedFrame& f) { return f.info.cameraSequence == sequence; });
}

int64_t statInt(const ReceivedFrame& f, proto::StatKey key) {
  auto v = f.stat(key);
  if (!v) {
    ADD_FAILURE() << "frame has no " << proto::statName(uint16_t(key));
    return -1;
  }
  if (auto* b = std::get_if<bool>(&*v)) return *b ? 1 : 0;
  if (auto* i = std::get_if<int64_t>(&*v)) return *i;
  return int64_t(std::get<double>(*v));
}

Image8 decode(const ReceivedFrame& f) { return f.picture(); }

double psnr(const Image8& a, const Image8& b) {
  if (a.width != b.width || a.height != b.height) return 0;
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    double d = double(a.pixels[i]) - double(b.pixels[i]);
    sum += d * d;
  }
  if (sum == 0) return std::numeric_limits<double>::infinity();
  double mse = sum / double(a.pixels.size());
  return 10 * std::log10(255.0 * 255.0 / mse);
}

std::optional<proto::Error> errorThenClose(probe::Connection& c, Millis timeout) {
  std::optional<proto::Error> error;
  auto deadline = std::chrono::steady_clock::now() + timeout;
  try {
    while (!error && std::chrono::steady_clock::now() < deadline) {
      auto m = c.receive(Millis(100));
      if (m) {
        if (auto* e = std::get_if<proto::Error>(&*m)) error = *e;
      }
    }
  } catch (const probe::ConnectionError& e) {
    ADD_FAILURE() << "closed without an Error: " << e.what();
    return std::nullopt;
  }
  if (!error) {
    ADD_FAILURE() << "no Error message";
    return std::nullopt;
  }
  EXPECT_TRUE(c.waitForClose(Millis(3000))) << "server did not close after the Error";
  return error;
}

}  // namespace paprsek::test
