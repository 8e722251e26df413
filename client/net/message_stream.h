#pragma once
// Turns the bytes received from a server into whole, validated messages.
// Each header is checked (magic, type, direction, flags, the type's cap)
// before any room is made for its payload. Used for the live connection
// and for replaying a recording, so both accept exactly the same input.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "protocol/codec.h"

namespace paprsek::client {

struct WireMessage {
  proto::ServerMessage message;
  uint64_t wireBytes = 0;  // header included
};

class MessageStream {
 public:
  void append(std::span<const uint8_t> bytes);
  /// The next whole message, nothing until one has arrived. Throws
  /// proto::ProtocolError on a bad header or payload; the stream is then
  /// out of step and the connection must be dropped.
  std::optional<WireMessage> next();
  size_t buffered() const { return buffer_.size() - start_; }

 private:
  std::vector<uint8_t> buffer_;
  size_t start_ = 0;  // bytes before this were consumed
};

}  // namespace paprsek::client
