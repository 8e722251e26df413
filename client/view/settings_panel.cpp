#include "view/settings_panel.h"

#include <imgui.h>

#include <algorithm>
#include <string>

namespace paprsek::client {
namespace {

using proto::SettingInfo;
using proto::Value;
using proto::ValueType;

Value defaultFor(const SettingInfo& info) {
  switch (info.type) {
    case ValueType::Bool:
      return false;
    case ValueType::Int:
      return int64_t(std::clamp(0.0, info.min, info.max));
    case ValueType::Float:
      return std::clamp(0.0, info.min, info.max);
  }
  return false;
}

}  // namespace

void SettingsPanel::drawSetting(const SettingInfo& info, const SettingValues& values,
                                PanelChanges& out) {
  uint16_t key = uint16_t(info.key);
  auto known = values.find(key);
  Value current = known != values.end() ? known->second : defaultFor(info);
  std::string label(info.name);
  ImGui::PushID(key);
  if (known == values.end()) ImGui::PushStyleVar(ImGuiStyleVar_Alpha, 0.6f);
  auto send = [&](Value v) { out.settings.push_back({info.key, v}); };
  if (info.type == ValueType::Bool) {
    bool v = std::get<bool>(current);
    if (ImGui::Checkbox(label.c_str(), &v)) send(v);
  } else if (!info.names.empty()) {
    int64_t v = std::get<int64_t>(current);
    std::string shown =
        v >= 0 && size_t(v) < info.names.size() ? std::string(info.names[size_t(v)]) : "?";
    if (ImGui::BeginCombo(label.c_str(), shown.c_str())) {
      for (size_t i = 0; i < info.names.size(); ++i)
        if (ImGui::Selectable(std::string(info.names[i]).c_str(), int64_t(i) == v))
          send(int64_t(i));
      ImGui::EndCombo();
    }
  } else if (!info.allowed.empty()) {
    int64_t v = std::get<int64_t>(current);
    if (ImGui::BeginCombo(label.c_str(), std::to_string(v).c_str())) {
      for (int64_t a : info.allowed)
        if (ImGui::Selectable(std::to_string(a).c_str(), a == v)) send(a);
      ImGui::EndCombo();
    }
  } else if (info.type == ValueType::Int && info.max - info.min <= 100) {
    int v = int(std::get<int64_t>(current));
    if (ImGui::SliderInt(label.c_str(), &v, int(info.min), int(info.max))) send(int64_t(v));
  } else {
    // Wide ranges are typed; sent once, when the field is left.
    Value& edit = edits_.try_emplace(key, current).first->second;
    if (info.type == ValueType::Int) {
      int v = int(std::get<int64_t>(edit));
      if (ImGui::InputInt(label.c_str(), &v))
        edit = int64_t(std::clamp(double(v), info.min, info.max));
    } else {
      double v = std::get<double>(edit);
      if (ImGui::InputDouble(label.c_str(), &v)) edit = std::clamp(v, info.min, info.max);
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) send(edit);
    if (!ImGui::IsItemActive()) edits_.erase(key);
  }
  if (known == values.end()) {
    ImGui::PopStyleVar();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the server's default until changed");
  }
  ImGui::PopID();
}

PanelChanges SettingsPanel::draw(bool* open, const SettingValues& values,
                                 const std::vector<proto::SceneInfo>& scenes,
                                 uint16_t currentScene) {
  PanelChanges out;
  if (!*open) return out;
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 8, 8), ImGuiCond_FirstUseEver,
                          ImVec2(1, 0));
  ImGui::SetNextWindowBgAlpha(0.8f);
  if (ImGui::Begin("Settings (F1)", open, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (ImGui::CollapsingHeader("Scenes", ImGuiTreeNodeFlags_DefaultOpen)) {
      for (size_t i = 0; i < scenes.size(); ++i) {
        std::string label = std::to_string(i + 1) + "  " + scenes[i].name +
                            (scenes[i].animated ? "  (animated)" : "");
        if (ImGui::Selectable(label.c_str(), i == currentScene)) out.scene = uint16_t(i);
      }
    }
    if (ImGui::CollapsingHeader("Settings", ImGuiTreeNodeFlags_DefaultOpen))
      for (const SettingInfo& info : proto::settingTable()) drawSetting(info, values, out);
  }
  ImGui::End();
  return out;
}

}  // namespace paprsek::client
