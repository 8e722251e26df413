#pragma once
// The settings panel (F1): a widget for every setting the protocol carries
// (built from its table, so new settings appear without new code) and the
// list of the server's scenes. It only reports what the user changed; the
// window sends it the same way as a key would.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "protocol/messages.h"

namespace paprsek::client {

using SettingValues = std::map<uint16_t, proto::Value>;

struct PanelChanges {
  std::vector<proto::SettingEntry> settings;
  std::optional<uint16_t> scene;
};

class SettingsPanel {
 public:
  /// `values` holds what the client believes each setting is (missing:
  /// the server's default, shown greyed until changed).
  PanelChanges draw(bool* open, const SettingValues& values,
                    const std::vector<proto::SceneInfo>& scenes, uint16_t currentScene);

 private:
  void drawSetting(const proto::SettingInfo& info, const SettingValues& values, PanelChanges& out);

  SettingValues edits_;  // numbers being typed, sent when the field is left
};

}  // namespace paprsek::client
