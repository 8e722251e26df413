#pragma once
// Error codes (the Error message) and the exception the codec throws.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace paprsek::proto {

enum class ErrorCode : uint16_t {
  BadHeader = 1,          // wrong magic or non-zero reserved flags
  UnknownType = 2,        // unknown, reserved or wrong-direction message type
  Oversized = 3,          // payload length over the type's cap
  Malformed = 4,          // truncated payload, trailing bytes, bad string length
  InvalidValue = 5,       // a field out of range: NaN camera, bad enum, unknown key
  UnexpectedMessage = 6,  // valid message at the wrong time (e.g. before Hello)
  VersionMismatch = 7,
  AuthFailed = 8,
  Timeout = 9,
  ServerFull = 10,
  ShuttingDown = 11,
  Unsupported = 12,   // valid request the server does not offer (yet)
  SlowConsumer = 13,  // the client stopped reading
  Internal = 14,
};

const char* errorCodeName(ErrorCode code);

/// A message that cannot be accepted. what() starts with the message type's
/// name, e.g. "SetCamera: fov must be in (0, 180), got 0".
class ProtocolError : public std::runtime_error {
 public:
  ProtocolError(ErrorCode code, uint16_t messageType, const std::string& text)
      : std::runtime_error(text), code_(code), messageType_(messageType) {}
  ErrorCode code() const { return code_; }
  uint16_t messageType() const { return messageType_; }

 private:
  ErrorCode code_;
  uint16_t messageType_;
};

}  // namespace paprsek::proto
