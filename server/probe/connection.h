#pragma once
// A blocking client connection with timeouts (POSIX sockets, TCP_NODELAY):
// whole messages out, whole validated messages in. Used by the probe and
// the integration tests, which also send deliberately broken bytes.

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "protocol/codec.h"

namespace paprsek::probe {

using Millis = std::chrono::milliseconds;

/// The connection failed or the server closed it.
class ConnectionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Connection {
 public:
  /// Throws ConnectionError when the server cannot be reached in time.
  /// A `receiveBuffer` (bytes, 0: the system's) set small makes a client
  /// that stops reading fill up quickly, as the tests need.
  Connection(const std::string& host, uint16_t port, Millis timeout, int receiveBuffer = 0);
  ~Connection();
  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&&) = delete;
  Connection(const Connection&) = delete;

  void send(std::span<const uint8_t> bytes);
  /// The next message; nothing when none came within `timeout`. Throws
  /// ConnectionError when the server closed, ProtocolError on bad input.
  std::optional<proto::ServerMessage> receive(Millis timeout);
  /// True when the server closes the connection within `timeout` (any
  /// messages before the close are discarded).
  bool waitForClose(Millis timeout);
  /// No more bytes from us (the server then sees end of stream).
  void shutdownSend();

  uint64_t bytesReceived() const { return bytesReceived_; }

 private:
  /// Reads whatever arrives within `timeout` into buffer_; false on timeout.
  bool fill(Millis timeout);
  std::optional<proto::ServerMessage> takeMessage();

  int fd_ = -1;
  std::vector<uint8_t> buffer_;  // received, not yet decoded
  uint64_t bytesReceived_ = 0;
};

}  // namespace paprsek::probe
