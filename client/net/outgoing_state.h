#pragma once
// What the client wants the server to render with, shared between the
// window (which changes it) and the network thread (which sends it). The
// newest camera wins; settings changes queue in order; everything the
// server accepted is sent again after a reconnect, so a new session starts
// where the old one stopped. Thread-safe.

#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

#include "protocol/messages.h"

namespace paprsek::client {

class OutgoingState {
 public:
  /// Each returns the sequence number frames will echo once it is applied.
  uint32_t setCamera(const proto::WireCamera& camera, uint64_t clientTimeUs);
  uint32_t changeSettings(std::vector<proto::SettingEntry> entries);
  void selectScene(uint16_t index);
  /// Frame acknowledgements count only on the connection that brought them.
  void ack(uint32_t connection, uint32_t frameNumber);

  uint32_t cameraSequence() const;
  uint32_t settingsSequence() const;
  std::optional<uint16_t> scene() const;

  /// The messages due on connection `connection`, encoded; marks them sent.
  std::vector<std::vector<uint8_t>> takeDue(uint32_t connection);
  /// A new connection: everything accepted so far is due again.
  void resendAll();
  /// Frames echoing settings `sequence` mean every change up to it held.
  void confirmSettings(uint32_t sequence);
  /// The server refused a change: undo every unconfirmed one; returns them.
  std::vector<proto::SettingEntry> rollBackUnconfirmed();

 private:
  mutable std::mutex mutex_;
  std::optional<proto::SetCamera> camera_;
  bool cameraDue_ = false;
  uint32_t cameraSequence_ = 0;
  uint32_t settingsSequence_ = 0;
  std::map<uint16_t, proto::Value> confirmed_;  // accepted state, resent on reconnect
  std::deque<proto::SetSettings> unconfirmed_;  // sent or due, no frame echoed yet
  size_t settingsDue_ = 0;                      // the last n of unconfirmed_ are unsent
  bool resendConfirmed_ = false;
  std::optional<uint16_t> scene_;
  bool sceneDue_ = false;
  std::vector<std::pair<uint32_t, uint32_t>> acks_;  // connection, frame
};

}  // namespace paprsek::client
