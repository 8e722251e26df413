#pragma once
// What the network thread reports to the window: the connection's state,
// received frames and statistics, and the server's refusals.

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "grid/grid_frame.h"
#include "grid/texture_bitmap.h"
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

/// A frame as received. JPEG frames are decoded by their view; grid frames
/// are decoded on the network thread (grid, or decodeError), and keep their
/// coded bytes for recording.
struct ReceivedFrame {
  proto::FrameInfo info;
  proto::StreamMode mode = proto::StreamMode::Jpeg;
  std::vector<uint8_t> payload;                   // the JPEG, or the coded grid
  uint64_t wireBytes = 0;                         // the whole message, header included
  uint64_t receivedUs = 0;                        // clientNowUs() at arrival
  uint32_t connection = 0;                        // which connection brought it (for acks)
  std::shared_ptr<const grid::GridFrame> grid{};  // grid frames decoded on arrival
  std::string decodeError{};                      // why a grid frame did not decode
  double decodeMs = 0;                            // its decoding time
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
/// A scene's texture for grid mode, assembled from its asset messages and
/// decoded on the network thread.
struct TextureArrived {
  uint16_t sceneIndex = 0;
  uint16_t textureId = 0;
  uint16_t textureCount = 0;  // the scene's textures
  std::shared_ptr<const grid::TextureBitmap> bitmap;
  std::shared_ptr<const std::vector<uint8_t>> coded;  // its asset bytes, for --record
};
/// Anything else worth showing: a server Error, a malformed message.
struct Problem {
  std::string text;
};

}  // namespace event

using LinkEvent =
    std::variant<event::Connected, event::StatusChanged, event::FrameArrived, event::StatsArrived,
                 event::PongArrived, event::SettingsRefused, event::TextureArrived, event::Problem>;

}  // namespace paprsek::client
