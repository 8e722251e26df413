#pragma once
// What the client believes the session's settings are, and the thesis's key
// actions on them (T, M, +/-, R, Space, Tab). Each action returns the
// entries to send, or a notice when the protocol has no such setting.

#include <string>
#include <variant>
#include <vector>

#include "protocol/messages.h"
#include "view/settings_panel.h"

namespace paprsek::client {

/// Why an action sent nothing.
struct Unavailable {
  std::string text;
};
using Change = std::variant<std::vector<proto::SettingEntry>, Unavailable>;

/// The thesis's grid sizes, cycled by M.
inline constexpr int kGridSizes[][2] = {{20, 15}, {40, 30}, {80, 60}, {160, 120}};

class SettingsModel {
 public:
  SettingsModel();
  const SettingValues& values() const { return values_; }
  /// Records entries the client sends.
  void apply(const std::vector<proto::SettingEntry>& entries);
  /// The server refused these: back to what they were before.
  void undo(const std::vector<proto::SettingEntry>& entries);
  /// Values the server reports (statistics with a setting's name).
  void observe(uint16_t key, const proto::Value& value);

  Change toggle(std::string_view name);
  Change cycleGrid();
  Change stepDepth(int delta);
  /// jpeg <-> grid; grid only when the server offers it.
  Change toggleMode(bool serverHasGrid);
  Change setMode(proto::StreamMode mode, bool serverHasGrid);

  std::optional<int64_t> intValue(std::string_view name) const;
  bool boolValue(std::string_view name, bool otherwise) const;

 private:
  SettingValues values_;
  SettingValues before_;  // each key's value before its last change
};

}  // namespace paprsek::client
