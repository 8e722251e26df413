#pragma once
// The heads-up display: what the client measures and what the server
// reports back about the frame shown.

#include <cstdint>
#include <optional>
#include <string>

#include "net/link_events.h"
#include "view/frame_view.h"

namespace paprsek::client {

struct HudData {
  double clientFps = 0;             // frames drawn per second
  double serverFps = 0;             // frames received per second
  std::optional<double> latencyMs;  // camera change to its frame shown
  std::optional<double> pingMs;
  double bandwidthMBps = 0;  // received, MB/s
  double bytesPerFrame = 0;
  std::string mode;  // jpeg / grid
  std::string kind;  // draft / refined / anti-aliased
  std::string scene;
  int frameWidth = 0, frameHeight = 0;
  std::optional<int64_t> gridWidth, gridHeight, gridDepth;  // when the server reports them
  std::optional<int64_t> rays, intersectionTests;
  float renderMs = 0, encodeMs = 0;
  FrameCost cost;
  bool orbiting = false, paused = false;
};

void drawHud(const HudData& hud);

}  // namespace paprsek::client
