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
  int handshakeTimeoutMs = 5000;
};

void checkExposure(const Options& o) {
  auto address = boost::asio::ip::make_address(o.server.bind);
  if (!address.is_loopback() && !o.server.token && !o.insecure)
    throw CLI::ValidationError("--bind", "serving " + o.server.bind +
                                             " without --token lets anyone on the network in; "
                                             "give a --token, or --insecure to mean it");
}

int run(Options& o) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("paprsek-server"));
  spdlog::set_level(spdlog::level::from_str(o.logLevel));
  if (!o.token.empty()) o.server.token = o.token;
  o.server.handshakeTimeout = std::chrono::milliseconds(o.handshakeTimeoutMs);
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
  app.add_option("--token", o.token, "Shared secret clients must prove they know")
      ->envname("PAPRSEK_TOKEN");
  app.add_flag("--insecure", o.insecure, "Allow a non-loopback --bind without --token");
  app.add_option("--max-clients", o.server.maxClients, "Clients served at once")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  app.add_option("--handshake-timeout", o.handshakeTimeoutMs,
                 "Milliseconds a new client has to complete the handshake")
      ->check(CLI::Range(10, 600000))
      ->capture_default_str();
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
