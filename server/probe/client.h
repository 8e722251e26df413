#pragma once
// The probe's side of the protocol over a Connection: handshake (with the
// token challenge), camera/settings/scene messages with sequence numbers,
// frames with their statistics, acknowledged as they arrive.

#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "grid/texture_bitmap.h"
#include "probe/asset_assembler.h"
#include "probe/connection.h"
#include "protocol/stats.h"
#include "render/texture/image.h"

namespace paprsek::probe {

/// The server sent an Error message.
class ServerError : public std::runtime_error {
 public:
  explicit ServerError(proto::Error e) : std::runtime_error(e.text), error(std::move(e)) {}
  proto::Error error;
};

/// The server asks for a token and none was given.
class TokenRequired : public std::runtime_error {
 public:
  TokenRequired() : std::runtime_error("the server requires a token (--token)") {}
};

struct ReceivedFrame {
  proto::FrameInfo info;
  bool grid = false;                                     // a GridFrame; else a JPEG Frame
  std::vector<uint8_t> jpeg;                             // a Frame's JPEG
  std::vector<uint8_t> gridBytes;                        // a GridFrame's grid, encodeGrid form
  std::shared_ptr<const grid::BitmapTextures> textures;  // the scene's, for a GridFrame
  std::optional<proto::Stats> stats;
  uint64_t wireBytes = 0;   // Frame or GridFrame message, header included
  uint64_t receivedUs = 0;  // on the client's clock
  /// Camera message to frame received, for the first frame of each camera;
  /// nothing for later frames of the same camera (refinements, animation).
  std::optional<double> latencyMs;

  /// A statistic by key, if the server sent it.
  std::optional<proto::Value> stat(proto::StatKey key) const;
  /// The picture as a client shows it: the JPEG decoded, or the grid
  /// reconstructed. Throws std::runtime_error naming what was wrong.
  Image8 picture() const;
};

struct ClientOptions {
  std::string host = "127.0.0.1";
  uint16_t port = 0;
  std::optional<std::string> token;
  std::string name = "paprsek-probe";
  Millis timeout{5000};   // connect and handshake
  bool autoAck = true;    // ack each frame as soon as it is received
  int receiveBuffer = 0;  // socket receive buffer in bytes; 0: the system's
};

class ProbeClient {
 public:
  /// Connects and completes the handshake; throws ConnectionError,
  /// ServerError (e.g. version mismatch, wrong token) or TokenRequired.
  explicit ProbeClient(const ClientOptions& options, uint16_t version = proto::kProtocolVersion);

  const proto::Welcome& welcome() const { return welcome_; }
  Connection& connection() { return connection_; }

  /// Each returns the sequence number the server will echo.
  uint32_t sendCamera(const proto::WireCamera& camera);
  uint32_t sendSettings(std::vector<proto::SettingEntry> entries);
  void selectScene(uint16_t index);
  void ping(uint64_t token);
  void ack(uint32_t frameNumber);
  void bye();
  /// Pings when nothing has been sent for `quiet`, so the server's idle
  /// timeout does not close a session that only watches.
  void keepAlive(Millis quiet);

  /// The next frame and its Stats; nothing when no frame came in time.
  /// Throws ServerError when the server sends an Error instead.
  std::optional<ReceivedFrame> nextFrame(Millis timeout);
  /// The next Pong (frames arriving meanwhile are acked and dropped).
  std::optional<proto::Pong> nextPong(Millis timeout);

  /// Microseconds on the probe's steady clock (the clientTimeUs it sends).
  uint64_t nowUs() const;
  /// The scene assets received so far.
  const AssetAssembler& assets() const { return assets_; }

 private:
  void handshake(const ClientOptions& options, uint16_t version);
  proto::ServerMessage expectMessage(Millis timeout, const char* waitingFor);
  /// The next message other than a scene asset (those go to assets_).
  std::optional<proto::ServerMessage> receive(Millis timeout);
  ReceivedFrame received(proto::FrameInfo info, uint64_t wireBytes);
  void awaitStats(ReceivedFrame& frame, Millis timeout);

  void send(const std::vector<uint8_t>& message);

  Connection connection_;
  AssetAssembler assets_;
  proto::Welcome welcome_;
  bool autoAck_;
  uint32_t cameraSequence_ = 0;
  uint32_t settingsSequence_ = 0;
  std::optional<uint32_t> lastTimedCamera_;
  std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastSent_ = epoch_;
};

}  // namespace paprsek::probe
