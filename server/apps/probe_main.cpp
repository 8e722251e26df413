// paprsek-probe: connects to a paprsek-server like a client, drives camera
// and settings, and reports what it measured (text or --json).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "probe/run.h"

namespace {

using namespace paprsek;
using namespace paprsek::probe;

struct Flags {
  std::string size;
  std::optional<int> quality;
  std::string mode;
  std::vector<std::string> set;
  std::string camera;
  std::string path = "still";
  double period = 4;
  std::string orbitCenter;
  std::string scriptFile;
  std::string save;
  std::string token;
  bool json = false;
  bool frameList = false;
};

proto::SettingEntry setting(const std::string& text, const std::string& flag) {
  try {
    return proto::parseSettingText(text);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError(flag, e.what());
  }
}

/// `count` comma-separated numbers for `flag`.
std::vector<float> parseNumbers(const std::string& text, const std::string& flag, size_t count) {
  std::vector<float> v;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    try {
      v.push_back(std::stof(item));
    } catch (const std::exception&) {
      throw CLI::ValidationError(flag, "'" + item + "' is not a number");
    }
  }
  if (v.size() != count)
    throw CLI::ValidationError(
        flag, "expected " + std::to_string(count) + " numbers, got " + std::to_string(v.size()));
  return v;
}

/// "ex,ey,ez,tx,ty,tz": an eye and a target.
Pose parsePose(const std::string& text) {
  auto v = parseNumbers(text, "--camera", 6);
  return {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
}

std::vector<ScriptStep> script(const Flags& f, RunOptions& o) {
  if (!f.scriptFile.empty()) {
    std::ifstream in(f.scriptFile);
    if (!in) throw CLI::ValidationError("--script", "cannot read " + f.scriptFile);
    std::stringstream text;
    text << in.rdbuf();
    o.endWithScript = true;
    try {
      return parseScript(text.str());
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--script", f.scriptFile + ": " + e.what());
    }
  }
  if (f.path == "orbit") {
    ScriptStep orbit;
    orbit.kind = ScriptStep::Kind::Orbit;
    orbit.seconds = kForever;
    orbit.period = f.period;
    if (!f.orbitCenter.empty()) {
      auto c = parseNumbers(f.orbitCenter, "--orbit-center", 3);
      orbit.look = {c[0], c[1], c[2]}, orbit.hasLook = true;
    }
    return {orbit};
  }
  return {};
}

void parseSave(const std::string& text, RunOptions& o) {
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item == "last") {
      o.saveLast = true;
      continue;
    }
    try {
      o.save.push_back(std::stoul(item));
    } catch (const std::exception&) {
      throw CLI::ValidationError("--save", "expected frame indices or 'last', got '" + item + "'");
    }
  }
}

RunOptions buildOptions(const Flags& f, RunOptions o) {
  if (!f.token.empty()) o.client.token = f.token;
  if (!f.size.empty()) {
    int w = 0, h = 0;
    char x = 0, rest = 0;
    if (std::sscanf(f.size.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X'))
      throw CLI::ValidationError("--size", "expected WIDTHxHEIGHT, got '" + f.size + "'");
    o.settings.push_back(setting("width=" + std::to_string(w), "--size"));
    o.settings.push_back(setting("height=" + std::to_string(h), "--size"));
  }
  if (f.quality)
    o.settings.push_back(setting("jpeg_quality=" + std::to_string(*f.quality), "--quality"));
  if (!f.mode.empty()) o.settings.push_back(setting("stream_mode=" + f.mode, "--mode"));
  for (const std::string& s : f.set) o.settings.push_back(setting(s, "--set"));
  if (!f.camera.empty()) o.camera = parsePose(f.camera);
  o.script = script(f, o);
  parseSave(f.save, o);
  if (!o.frames && !o.seconds && !o.endWithScript) o.frames = 10;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"paprsek-probe: drive and measure a paprsek-server without a display"};
  Flags f;
  RunOptions o;
  app.add_option("--host", o.client.host, "Server address")->capture_default_str();
  app.add_option("--port", o.client.port, "Server port")->required();
  app.add_option("--token", f.token, "Token, if the server asks for one")->envname("PAPRSEK_TOKEN");
  app.add_option("--scene", o.scene, "Switch to this scene (a name or an index)");
  app.add_option("--size", f.size, "Frame size WIDTHxHEIGHT");
  app.add_option("--quality", f.quality, "JPEG quality")->check(CLI::Range(1, 100));
  app.add_option("--mode", f.mode, "Stream mode: jpeg or grid (grid drafts are reconstructed)")
      ->check(CLI::IsMember({"jpeg", "grid"}));
  app.add_option("--set", f.set, "A setting NAME=VALUE (repeatable; docs/PROTOCOL.md)");
  app.add_option("--camera", f.camera, "Start camera ex,ey,ez,tx,ty,tz (default: the scene's)");
  app.add_option("--path", f.path, "Camera path: still or orbit")
      ->check(CLI::IsMember({"still", "orbit"}))
      ->capture_default_str();
  app.add_option("--period", f.period, "Orbit: seconds per turn")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--orbit-center", f.orbitCenter,
                 "Orbit: circle this point x,y,z (default: the target)");
  app.add_option("--script", f.scriptFile,
                 "Camera script file (steps: still, orbit, fly, set, scene)");
  app.add_option("--rate", o.cameraRate, "Camera messages per second while moving")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  app.add_option("--reconnect", o.reconnectSeconds,
                 "On a lost connection, keep reconnecting for this many seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--frames", o.frames, "Stop after this many frames (default 10)");
  app.add_option("--frame-timeout", o.frameTimeoutSeconds,
                 "Fail when no frame arrives for this many seconds (runs that end on --frames)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--seconds", o.seconds, "Stop after this many seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--save", f.save, "Frames to save as PNG: indices and/or 'last', e.g. 0,5,last");
  app.add_option("--out", o.outDir, "Folder for saved frames")->capture_default_str();
  app.add_flag("--json", f.json, "Print the report as JSON");
  app.add_flag("--frame-list", f.frameList, "Include every frame in the JSON report");
  try {
    app.parse(argc, argv);
    Report report = runProbe(buildOptions(f, std::move(o)));
    if (f.json)
      std::cout << report.toJson(f.frameList).dump(2) << "\n";
    else
      std::cout << report.toText();
    return report.toJson(false)["error"].is_null() ? 0 : 1;
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "paprsek-probe: " << e.what() << "\n";
    return 1;
  }
}
