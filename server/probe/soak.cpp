#include "probe/soak.h"

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

namespace paprsek::probe {
namespace {

using Clock = std::chrono::steady_clock;
using proto::SettingEntry;
using proto::SettingKey;

/// Settings a client might change to; all valid, all cheap enough to
/// keep frames flowing on a small machine.
std::vector<SettingEntry> randomSettings(std::mt19937& rng) {
  auto pick = [&](int n) { return int(rng() % uint32_t(n)); };
  static constexpr int kSizes[][2] = {{96, 72}, {160, 120}, {240, 180}, {320, 240}};
  static constexpr int64_t kPackets[] = {1, 4, 8, 16};
  const auto& size = kSizes[pick(4)];
  std::vector<SettingEntry> s{{SettingKey::Width, int64_t(size[0])},
                              {SettingKey::Height, int64_t(size[1])}};
  switch (pick(8)) {
    case 0:
      s.push_back({SettingKey::Shadows, pick(2) == 0});
      break;
    case 1:
      s.push_back({SettingKey::Accel, int64_t(pick(2))});
      break;
    case 2:
      s.push_back({SettingKey::PacketWidth, kPackets[pick(4)]});
      break;
    case 3:
      s.push_back({SettingKey::JpegQuality, int64_t(30 + pick(70))});
      break;
    case 4:
      s.push_back({SettingKey::AnimationPaused, pick(2) == 0});
      break;
    case 5: {  // grid mode, on one of the thesis's base grids
      static constexpr int64_t kGrids[][2] = {{20, 15}, {40, 30}, {80, 60}};
      const auto& g = kGrids[pick(3)];
      s.push_back({SettingKey::StreamMode, int64_t(pick(2))});
      s.push_back({SettingKey::GridWidth, g[0]});
      s.push_back({SettingKey::GridHeight, g[1]});
      break;
    }
    case 6:
      s.push_back({SettingKey::Subsample, pick(2) == 0});
      break;
    default:
      s.push_back({SettingKey::Refinement, pick(2) == 0});
      s.push_back({SettingKey::RefineDelayMs, int64_t(pick(300))});
  }
  return s;
}

class Soak {
 public:
  explicit Soak(const SoakOptions& o) : o_(o), until_(Clock::now() + seconds(o.seconds)) {}

  void clientLoop(uint32_t seed) {
    std::mt19937 rng(seed);
    while (Clock::now() < until_) {
      try {
        session(rng);
      } catch (const std::exception& e) {
        error(e.what());
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
  }

  /// The counts so far (memory and time are the caller's).
  SoakReport counts() {
    std::lock_guard lock(mutex_);
    SoakReport r = report_;
    r.frames = frames_;
    r.sessions = sessions_;
    r.politeCloses = polite_;
    r.abruptCloses = abrupt_;
    r.settingsChanges = settings_;
    return r;
  }

 private:
  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }

  void error(const std::string& what) {
    std::lock_guard lock(mutex_);
    if (report_.errors++ == 0) report_.firstError = what;
  }

  /// One connection: stream for a random while, then leave.
  void session(std::mt19937& rng) {
    ProbeClient client(o_.client);
    ++sessions_;
    uint16_t scene = uint16_t(rng() % client.welcome().scenes.size());
    if (rng() % 2)
      client.selectScene(scene);
    else
      scene = client.welcome().currentScene;
    client.sendSettings(randomSettings(rng));
    proto::WireCamera camera = client.welcome().scenes[scene].camera;
    auto leaveAt = std::min(until_, Clock::now() + seconds(0.3 + double(rng() % 4000) / 1000));
    while (Clock::now() < leaveAt) {
      int action = int(rng() % 20);
      if (action < 12) {
        camera.eye[0] += float(int(rng() % 21) - 10) * 0.02f;
        client.sendCamera(camera);
      } else if (action == 12) {
        client.sendSettings(randomSettings(rng));
        ++settings_;
      } else if (action == 13) {
        client.ping(rng());
      }
      if (client.nextFrame(std::chrono::milliseconds(30))) ++frames_;
    }
    if (rng() % 2) {
      client.bye();
      client.connection().waitForClose(std::chrono::milliseconds(2000));
      ++polite_;
    } else {
      ++abrupt_;  // the destructor closes the socket mid-stream
    }
  }

  const SoakOptions& o_;
  Clock::time_point until_;
  std::mutex mutex_;
  SoakReport report_;  // errors; the rest are counted below without the lock
  std::atomic<uint64_t> frames_{0}, sessions_{0}, polite_{0}, abrupt_{0}, settings_{0};
};

}  // namespace

long residentKiB(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

SoakReport runSoak(const SoakOptions& o) {
  auto rss = [&] { return o.serverPid ? residentKiB(*o.serverPid) : -1; };
  auto start = Clock::now();
  long rssStart = rss();
  Soak soak(o);
  std::vector<std::thread> threads;
  for (int i = 0; i < o.clients; ++i)
    threads.emplace_back([&soak, seed = o.seed * 1000 + uint32_t(i)] { soak.clientLoop(seed); });
  long rssWarm = -1;
  auto warm = start + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(std::min(o.warmUpSeconds, o.seconds)));
  std::this_thread::sleep_until(warm);
  rssWarm = rss();
  for (auto& t : threads) t.join();

  SoakReport r = soak.counts();
  r.rssStartKiB = rssStart;
  r.rssWarmKiB = rssWarm;
  r.rssEndKiB = rss();
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

nlohmann::json SoakReport::toJson() const {
  double growth = rssWarmKiB > 0 ? 100.0 * double(rssEndKiB - rssWarmKiB) / double(rssWarmKiB) : 0;
  return {{"seconds", seconds},
          {"frames", frames},
          {"frames_per_second", seconds > 0 ? double(frames) / seconds : 0},
          {"sessions", sessions},
          {"polite_closes", politeCloses},
          {"abrupt_closes", abruptCloses},
          {"settings_changes", settingsChanges},
          {"errors", errors},
          {"first_error", firstError},
          {"server_rss_kib",
           {{"start", rssStartKiB},
            {"after_warm_up", rssWarmKiB},
            {"end", rssEndKiB},
            {"growth_after_warm_up_percent", growth}}}};
}

std::string SoakReport::toText() const {
  nlohmann::json j = toJson();
  std::ostringstream out;
  out << "soak: " << seconds << " s, " << frames << " frames (" << j["frames_per_second"] << "/s), "
      << sessions << " sessions (" << politeCloses << " bye, " << abruptCloses << " abrupt), "
      << settingsChanges << " settings changes\n"
      << "errors: " << errors << (errors ? " (first: " + firstError + ")" : "") << "\n";
  if (rssStartKiB > 0)
    out << "server RSS: start " << rssStartKiB << " KiB, after warm-up " << rssWarmKiB
        << " KiB, end " << rssEndKiB << " KiB ("
        << j["server_rss_kib"]["growth_after_warm_up_percent"].get<double>() << "% growth)\n";
  return out.str();
}

}  // namespace paprsek::probe
