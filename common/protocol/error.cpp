#include "protocol/error.h"

namespace paprsek::proto {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::BadHeader:
      return "bad header";
    case ErrorCode::UnknownType:
      return "unknown type";
    case ErrorCode::Oversized:
      return "oversized";
    case ErrorCode::Malformed:
      return "malformed";
    case ErrorCode::InvalidValue:
      return "invalid value";
    case ErrorCode::UnexpectedMessage:
      return "unexpected message";
    case ErrorCode::VersionMismatch:
      return "version mismatch";
    case ErrorCode::AuthFailed:
      return "authentication failed";
    case ErrorCode::Timeout:
      return "timeout";
    case ErrorCode::ServerFull:
      return "server full";
    case ErrorCode::ShuttingDown:
      return "shutting down";
    case ErrorCode::Unsupported:
      return "unsupported";
    case ErrorCode::SlowConsumer:
      return "slow consumer";
    case ErrorCode::Internal:
      return "internal error";
  }
  return "unknown error";
}

}  // namespace paprsek::proto
