#pragma once
// The client's command line.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

namespace paprsek::client {

struct ClientOptions {
  std::string host = "127.0.0.1";
  uint16_t port = 7411;
  std::optional<std::string> token;
  std::string mode = "jpeg";  // jpeg or grid
  int width = 1280, height = 720;
  bool fullscreen = false;
  std::optional<int> frames;              // quit after this many frames are shown
  std::optional<std::string> screenshot;  // saved when quitting
  std::optional<std::string> script;
  std::optional<std::string> record, replay;
  bool events = false;    // one line per event on stdout, for scripts and tests
  double maxSeconds = 0;  // give up (exit 3) after this long; 0: never
  bool vsync = true;
  int pingMs = 1000;
  bool hud = true;
};

/// The options, or the exit code when the program should stop (--help, or
/// a usage error already printed).
std::variant<ClientOptions, int> parseOptions(int argc, char** argv);

}  // namespace paprsek::client
