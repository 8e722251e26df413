// Issue 7's lifecycle cases: SIGTERM while streaming to 8 clients, a server
// killed and restarted under a reconnecting probe, and failed token
// attempts limited per address.

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "harness.h"
#include "render/texture/image_io.h"

namespace paprsek::test {
namespace {

using Clock = std::chrono::steady_clock;
using proto::ErrorCode;

TEST(Lifecycle, SigtermWhileStreamingToEightClientsClosesAllCleanly) {
  ServerProcess server;
  std::vector<std::unique_ptr<ProbeClient>> clients;
  for (int i = 0; i < 8; ++i) {
    clients.push_back(std::make_unique<ProbeClient>(clientOptions(server)));
    auto s = quietSettings(96, 72);
    s[2] = {proto::SettingKey::AnimationPaused, false};
    clients.back()->sendSettings(s);
    clients.back()->sendCamera(shiftedCamera(*clients.back(), 1, 0.2f * float(i)));
  }
  for (auto& c : clients) ASSERT_TRUE(c->nextFrame(Millis(5000)));
  auto start = Clock::now();
  server.process().signal(SIGTERM);
  int told = 0, closed = 0;
  for (auto& c : clients) {
    try {
      while (c->nextFrame(Millis(3000))) {
      }
    } catch (const probe::ServerError& e) {
      told += e.error.code == ErrorCode::ShuttingDown;
    } catch (const probe::ConnectionError&) {
    }
    closed += c->connection().waitForClose(Millis(3000));
  }
  EXPECT_EQ(told, 8);
  EXPECT_EQ(closed, 8);
  // Exit status 0 and no sanitizer report: checked when `server` goes.
  EXPECT_EQ(server.process().wait(Millis(5000)), 0) << server.process().stderrText();
  EXPECT_LT(Clock::now() - start, Millis(4000));
}

TEST(Lifecycle, ProbeReconnectsToARestartedServerAndGetsFullFrames) {
  auto first = std::make_unique<ChildProcess>(PAPRSEK_SERVER_BIN, serverArgs(0, {}));
  uint16_t port = listeningPort(*first);
  auto dir = std::filesystem::temp_directory_path() / ("reconnect-" + std::to_string(getpid()));
  ChildProcess probe(PAPRSEK_PROBE_BIN,
                     {"--port", std::to_string(port), "--size", "160x120", "--seconds", "4",
                      "--reconnect", "3", "--set", "animation_paused=false", "--json",
                      "--frame-list", "--save", "last", "--out", dir.string()});
  std::this_thread::sleep_for(Millis(1000));
  first->signal(SIGKILL);  // no goodbye at all
  first->wait(Millis(2000));
  first.reset();
  std::this_thread::sleep_for(Millis(500));
  ServerProcess second({}, port);

  std::string out = probe.readAll(Millis(15000));
  EXPECT_EQ(probe.wait(Millis(2000)), 0) << out << probe.stderrText();
  nlohmann::json r = nlohmann::json::parse(out, nullptr, false);
  ASSERT_FALSE(r.is_discarded()) << out;
  EXPECT_TRUE(r["error"].is_null()) << r["error"].dump();
  EXPECT_EQ(r["reconnects"], 1);
  // Frame numbers start again at 1 on the new connection.
  int restarts = 0;
  for (const auto& f : r["frame_list"]) restarts += f["number"] == 1;
  EXPECT_EQ(restarts, 2);
  EXPECT_GT(r["frames"].get<int>(), 10);
  Image8 last = readImage(dir / ("frame-" + std::to_string(r["frames"].get<int>() - 1) + ".png"));
  EXPECT_EQ(last.width, 160);
  EXPECT_EQ(last.height, 120);
  std::filesystem::remove_all(dir);
}

TEST(Lifecycle, FailedTokenAttemptsAreLimitedPerAddress) {
  ServerProcess server({"--token", "right", "--auth-failures", "2", "--auth-window", "3000"});
  auto attempt = [&](const char* token) -> std::optional<proto::Error> {
    auto o = clientOptions(server);
    o.token = token;
    try {
      ProbeClient c(o);
      return std::nullopt;
    } catch (const probe::ServerError& e) {
      return e.error;
    }
  };
  for (int i = 0; i < 2; ++i) {
    auto e = attempt("wrong");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->text, "AuthResponse: wrong token");
  }
  auto failedBy = Clock::now();     // both failures are no later than this
  auto limited = attempt("right");  // even the right token, for now
  ASSERT_TRUE(limited);
  EXPECT_EQ(limited->code, ErrorCode::AuthFailed);
  EXPECT_NE(
      limited->text.find("Hello: too many failed token attempts from 127.0.0.1; try again in"),
      std::string::npos)
      << limited->text;
  std::this_thread::sleep_until(failedBy + Millis(3100));
  EXPECT_FALSE(attempt("right")) << "still refused after the window";
}

TEST(Lifecycle, BadBindAddressIsNamed) {
  ChildProcess server(PAPRSEK_SERVER_BIN, {"--bind", "not-an-address", "--port", "0"});
  EXPECT_NE(server.wait(Millis(10000)), 0);
  EXPECT_NE(server.stderrText().find("'not-an-address' is not an IP address"), std::string::npos)
      << server.stderrText();
}

}  // namespace
}  // namespace paprsek::test
