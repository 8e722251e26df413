#include "view/hud.h"

#include <imgui.h>

namespace paprsek::client {
namespace {

void optionalInt(const char* label, const std::optional<int64_t>& v) {
  if (v)
    ImGui::Text("%s %lld", label, static_cast<long long>(*v));
  else
    ImGui::TextDisabled("%s -", label);
}

}  // namespace

void drawHud(const HudData& h) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.55f);
  constexpr ImGuiWindowFlags kFlags =
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
      ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
      ImGuiWindowFlags_NoSavedSettings;
  if (!ImGui::Begin("HUD", nullptr, kFlags)) return ImGui::End();
  ImGui::Text("client %.1f fps   server %.1f fps", h.clientFps, h.serverFps);
  if (h.latencyMs)
    ImGui::Text("latency %.1f ms", *h.latencyMs);
  else
    ImGui::TextDisabled("latency -");
  if (h.pingMs) ImGui::Text("ping %.1f ms", *h.pingMs);
  ImGui::Text("%.2f MB/s   %.1f KB/frame", h.bandwidthMBps, h.bytesPerFrame / 1024.0);
  ImGui::Text("%s %dx%d  %s  %s", h.mode.c_str(), h.frameWidth, h.frameHeight, h.kind.c_str(),
              h.scene.c_str());
  if (h.gridWidth && h.gridHeight)
    ImGui::Text("grid %lldx%lld", static_cast<long long>(*h.gridWidth),
                static_cast<long long>(*h.gridHeight));
  else
    ImGui::TextDisabled("grid -");
  optionalInt("depth", h.gridDepth);
  optionalInt("rays", h.rays);
  optionalInt("intersection tests", h.intersectionTests);
  ImGui::Text("server: render %.1f ms, encode %.1f ms", h.renderMs, h.encodeMs);
  ImGui::Text("client: decode %.2f, upload %.2f, draw %.2f ms", h.cost.decodeMs, h.cost.uploadMs,
              h.cost.drawMs);
  if (h.orbiting || h.paused)
    ImGui::Text("%s%s", h.orbiting ? "orbit  " : "", h.paused ? "animation paused" : "");
  ImGui::End();
}

}  // namespace paprsek::client
