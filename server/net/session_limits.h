#pragma once
// The limits every session runs under (server flags; docs/PROTOCOL.md,
// "Limits and deadlines"). Timeouts are in milliseconds so that tests can
// run them in seconds.

#include <chrono>
#include <cstddef>

namespace paprsek::net {

struct SessionLimits {
  /// Hello (and the token exchange) must be done within this.
  std::chrono::milliseconds handshake{5000};
  /// A message must arrive whole within this of its first byte.
  std::chrono::milliseconds message{10000};
  /// A session with no message for this long is closed (Ping keeps it open).
  std::chrono::milliseconds idle{60000};
  /// A queued write that makes no progress for this long closes the session.
  std::chrono::milliseconds write{10000};
  /// Messages queued for one client (frames are bounded by credits; this
  /// bounds pongs and the rest); one more closes the session.
  size_t maxQueuedMessages = 64;
};

}  // namespace paprsek::net
