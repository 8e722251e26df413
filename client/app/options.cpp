#include "app/options.h"

#include <CLI/CLI.hpp>
#include <cstdio>

namespace paprsek::client {
namespace {

void parseSize(const std::string& text, ClientOptions& o) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 1 ||
      h < 1 || w > 4096 || h > 4096)
    throw CLI::ValidationError("--size",
                               "expected WIDTHxHEIGHT within 1..4096, got '" + text + "'");
  o.width = w, o.height = h;
}

}  // namespace

std::variant<ClientOptions, int> parseOptions(int argc, char** argv) {
  CLI::App app{"paprsek-client: shows what a paprsek-server renders and flies its camera"};
  ClientOptions o;
  std::string size = "1280x720", token;
  app.add_option("--host", o.host, "Server address")->capture_default_str();
  app.add_option("--port", o.port, "Server port")->capture_default_str();
  app.add_option("--token", token, "Shared secret of a server started with --token")
      ->envname("PAPRSEK_TOKEN");
  app.add_option("--mode", o.mode, "Stream mode: jpeg or grid")
      ->check(CLI::IsMember({"jpeg", "grid"}))
      ->capture_default_str();
  app.add_option("--size", size, "Window and frame size WIDTHxHEIGHT")->capture_default_str();
  app.add_flag("--fullscreen", o.fullscreen, "Start in full screen (F11 toggles)");
  app.add_option("--frames", o.frames, "Quit after this many frames are shown")
      ->check(CLI::Range(1, 1 << 30));
  app.add_option("--screenshot", o.screenshot, "Save the last picture shown (PNG) when quitting");
  app.add_option("--script", o.script,
                 "Scripted input: timed keys and camera moves (docs/CLIENT.md)");
  auto* record = app.add_option("--record", o.record, "Save every frame received to this file");
  app.add_option("--replay", o.replay, "Show a recording with no server; prints the per-frame cost")
      ->excludes(record);
  app.add_flag("--events", o.events, "Print connection states, frames and notices on stdout");
  app.add_option("--max-seconds", o.maxSeconds, "Give up (exit status 3) after this long")
      ->check(CLI::Range(0.0, 1e6));
  app.add_flag("!--no-vsync", o.vsync, "Draw as fast as possible");
  app.add_flag("!--no-hud", o.hud, "Start with the HUD hidden");
  app.add_option("--ping-ms", o.pingMs, "Keep-alive ping after this long with nothing sent")
      ->check(CLI::Range(50, 60000))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
    parseSize(size, o);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!token.empty()) o.token = token;
  return o;
}

}  // namespace paprsek::client
