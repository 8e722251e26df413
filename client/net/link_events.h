#pragma once
// What the network thread reports to the window: the connection's state,
// received frames and statistics, and the server's refusals.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "protocol/messages.h"

namespace paprsek::client {

enum class LinkState {
  Connecting,    // dialling or in the handshake
  Connected,     // Welcome received, streaming
  Reconnecting,  // lost; the next attempt is due at retryInMs
  Refused,       // the server said no: version, token or full (see detail)
};

const char* linkStateName(LinkState state);

struct LinkStatus {
  LinkState state = LinkState::Connecting;
  std::string detail;  // why: the error text, or "host:port"
  int retryInMs = 0;   // Reconnecting, and Refused when a retry will come
  bool final = false;  // Refused for good (wrong version or token): no retry
};

/// A frame as received, before decoding; JPEG now, grid frames later.
struct ReceivedFrame {
  proto::FrameInfo info;
  proto::StreamMode mode = proto::StreamMode::Jpeg;
  std::vector<uint8_t> payload;  // the JPEG (or, later, the coded grid)
  uint64_t wireBytes = 0;        // the whole message, header included
  uint64_t receivedUs = 0;       // clientNowUs() at arrival
  uint32_t connection = 0;       // which connection brought it (for acks)
};

namespace event {

struct Connected {
  proto::Welcome welcome;
  uint32_t connection = 0;
};
struct StatusChanged {
  LinkStatus status;
};
struct FrameArrived {
  ReceivedFrame frame;
};
struct StatsArrived {
  proto::Stats stats;
};
struct PongArrived {
  double roundTripMs = 0;
};
/// The server refused a settings change and closed; the change is undone
/// (not resent on reconnect) and `entries` lists what was refused.
struct SettingsRefused {
  proto::Error error;
  std::vector<proto::SettingEntry> entries;
};
/// Anything else worth showing: a server Error, a malformed message.
struct Problem {
  std::string text;
};

}  // namespace event

using LinkEvent =
    std::variant<event::Connected, event::StatusChanged, event::FrameArrived, event::StatsArrived,
                 event::PongArrived, event::SettingsRefused, event::Problem>;

}  // namespace paprsek::client
