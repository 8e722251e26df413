#include "view/overlays.h"

#include <imgui.h>

#include "input/key_map.h"

namespace paprsek::client {
namespace {

constexpr ImGuiWindowFlags kOverlay =
    ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
    ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoSavedSettings;

void centreNextWindow(float yFraction) {
  ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y * yFraction), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
}

}  // namespace

void drawHelp(bool* open) {
  if (!*open) return;
  centreNextWindow(0.5f);
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("Keys", open, kOverlay)) {
    ImGui::TextUnformatted("Keys (H hides this)");
    ImGui::Separator();
    if (ImGui::BeginTable("keys", 2)) {
      for (const KeyBinding& b : keyBindings()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(b.name.data(), b.name.data() + b.name.size());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(b.help.data(), b.help.data() + b.help.size());
      }
      ImGui::EndTable();
    }
    ImGui::Separator();
    ImGui::TextUnformatted("Mouse: drag to look (or orbit), wheel for the field of view");
  }
  ImGui::End();
}

void drawStatusBanner(const LinkStatus& s, const std::string& server) {
  if (s.state == LinkState::Connected) return;
  centreNextWindow(0.4f);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Connection", nullptr, kOverlay | ImGuiWindowFlags_NoInputs);
  switch (s.state) {
    case LinkState::Connecting:
      ImGui::Text("Connecting to %s ...", server.c_str());
      break;
    case LinkState::Reconnecting:
      ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "Disconnected from %s", server.c_str());
      ImGui::TextWrapped("%s", s.detail.c_str());
      ImGui::Text("Reconnecting in %.1f s", s.retryInMs / 1000.0);
      break;
    case LinkState::Refused:
      ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "Refused by %s", server.c_str());
      ImGui::TextWrapped("%s", s.detail.c_str());
      if (s.final)
        ImGui::TextUnformatted("Not retrying: fix the version or --token and start again.");
      else
        ImGui::Text("Trying again in %.1f s", s.retryInMs / 1000.0);
      break;
    case LinkState::Connected:
      break;
  }
  ImGui::End();
}

void drawNotices(const std::deque<Notice>& notices) {
  if (notices.empty()) return;
  ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y - 12), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.7f);
  ImGui::Begin("Notices", nullptr, kOverlay | ImGuiWindowFlags_NoInputs);
  for (const Notice& n : notices) {
    if (n.error)
      ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", n.text.c_str());
    else
      ImGui::TextUnformatted(n.text.c_str());
  }
  ImGui::End();
}

}  // namespace paprsek::client
