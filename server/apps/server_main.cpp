// paprsek-server: renders for every connected client and streams frames.

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "net/server.h"

#ifndef PAPRSEK_SCENES_DIR
#define PAPRSEK_SCENES_DIR "scenes"
#endif

namespace {

using namespace paprsek;

struct Options {
  net::ServerOptions server;
  std::string scene = "mirrors";
  std::string scenesDir = PAPRSEK_SCENES_DIR;
  std::string token;
  bool insecure = false;
  std::string logLevel = "info";
  // Limits in milliseconds (net::SessionLimits).
  int handshakeMs = 5000;
  int messageMs = 10000;
  int idleMs = 60000;
  int writeMs = 10000;
  int authWindowMs = 60000;
};

void checkExposure(const Options& o) {
  boost::system::error_code ec;
  auto address = boost::asio::ip::make_address(o.server.bind, ec);
  if (ec) throw CLI::ValidationError("--bind", "'" + o.server.bind + "' is not an IP address");
  if (!address.is_loopback() && !o.server.token && !o.insecure)
    throw CLI::ValidationError("--bind", "serving " + o.server.bind +
                                             " without --token lets anyone on the network in; "
                                             "give a --token, or --insecure to mean it");
}

int run(Options& o) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("paprsek-server"));
  spdlog::set_level(spdlog::level::from_str(o.logLevel));
  if (!o.token.empty()) o.server.token = o.token;
  using std::chrono::milliseconds;
  o.server.limits.handshake = milliseconds(o.handshakeMs);
  o.server.limits.message = milliseconds(o.messageMs);
  o.server.limits.idle = milliseconds(o.idleMs);
  o.server.limits.write = milliseconds(o.writeMs);
  o.server.authWindow = milliseconds(o.authWindowMs);
  checkExposure(o);
  auto catalog = net::SceneCatalog::load(o.scenesDir, o.scene);
  for (const std::string& w : catalog.warnings()) spdlog::warn("scene skipped: {}", w);
  spdlog::info("{} scenes from {}; starting with '{}'", catalog.size(), o.scenesDir,
               catalog.at(catalog.initialIndex()).name);
  net::Server server(o.server, std::move(catalog));
  auto endpoint = server.endpoint();
  // The first line on stdout, for scripts and tests started with --port 0.
  std::cout << "listening on " << endpoint.address().to_string() << ":" << endpoint.port()
            << std::endl;
  spdlog::info("listening on {}:{}{}", endpoint.address().to_string(), endpoint.port(),
               o.server.token ? " (token required)" : "");
  server.run();
  spdlog::info("stopped");
  return 0;
}

void addMillis(CLI::App& app, const std::string& flag, int& value, const std::string& what) {
  app.add_option(flag, value, what + " (milliseconds)")
      ->check(CLI::Range(10, 3600000))
      ->capture_default_str();
}

void addLimits(CLI::App& app, Options& o) {
  addMillis(app, "--handshake-timeout", o.handshakeMs,
            "Time a new client has to complete the handshake");
  addMillis(app, "--message-timeout", o.messageMs,
            "Time a message has to arrive whole after its first byte (slow senders are closed)");
  addMillis(app, "--idle-timeout", o.idleMs,
            "Silence after which a session is closed (clients ping to stay)");
  addMillis(app, "--write-timeout", o.writeMs,
            "Time a queued write may make no progress before the client is dropped");
  app.add_option("--max-queued", o.server.limits.maxQueuedMessages,
                 "Messages queued for one client before it is dropped as not reading")
      ->check(CLI::Range(4, 4096))
      ->capture_default_str();
  app.add_option("--send-buffer", o.server.sendBuffer,
                 "Kernel send buffer per client in bytes (0: the system's); with --write-timeout "
                 "it bounds what a client that stops reading can hold up")
      ->check(CLI::Range(0, 64 << 20))
      ->capture_default_str();
  app.add_option("--auth-failures", o.server.authFailures,
                 "Wrong tokens per address within --auth-window before it is refused")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  addMillis(app, "--auth-window", o.authWindowMs, "Window of the failed-token limit");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"paprsek-server: streams ray-traced frames to Paprsek clients"};
  Options o;
  app.add_option("--bind", o.server.bind, "Address to listen on")->capture_default_str();
  app.add_option("--port", o.server.port, "TCP port (0: pick a free one and print it)")
      ->capture_default_str();
  app.add_option("--scene", o.scene, "Starting scene: a file or a scene name in --scenes")
      ->capture_default_str();
  app.add_option("--scenes", o.scenesDir, "Folder of scenes clients may switch to")
      ->capture_default_str();
  app.add_option("--threads", o.server.threads, "Render threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  app.add_option("--frames-at-once", o.server.framesAtOnce,
                 "Frames of different clients rendered concurrently (0: two per render thread)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  app.add_option("--token", o.token, "Shared secret clients must prove they know")
      ->envname("PAPRSEK_TOKEN");
  app.add_flag("--insecure", o.insecure, "Allow a non-loopback --bind without --token");
  app.add_option("--max-clients", o.server.maxClients, "Clients served at once")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  addLimits(app, o);
  app.add_option("--log-level", o.logLevel, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
    return run(o);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "paprsek-server: " << e.what() << "\n";
    return 1;
  }
}
