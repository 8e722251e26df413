#pragma once
// Connecting a TCP client socket (POSIX) within a deadline, for the probe
// and the client: every address the name resolves to is tried in turn,
// and the socket comes back with TCP_NODELAY on (camera and ack messages
// are small: no Nagle delay).

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace paprsek::net {

/// The name did not resolve or no address accepted in time; what() names
/// the host, the port and the reason.
class ConnectFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ConnectOptions {
  int receiveBuffer = 0;     // SO_RCVBUF before connecting, so the window follows it; 0: default
  bool nonBlocking = false;  // leave the descriptor non-blocking
};

/// The connected descriptor, which the caller closes.
int connectTcp(const std::string& host, uint16_t port, std::chrono::milliseconds timeout,
               ConnectOptions options = {});

}  // namespace paprsek::net
