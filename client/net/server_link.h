#pragma once
// The client's connection to a render server, run on its own thread: the
// handshake (with the token challenge), sending the newest camera and
// settings as soon as they change, acknowledgements, keep-alive pings while
// idle, and reconnection with exponential backoff when the server goes
// away. The window talks to it through OutgoingState and takes events.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "decode/grid_decoder.h"
#include "net/link_events.h"
#include "net/outgoing_state.h"
#include "net/tcp_socket.h"

namespace paprsek::client {

struct LinkOptions {
  std::string host = "127.0.0.1";
  uint16_t port = 7411;
  std::optional<std::string> token;
  std::string clientName = "paprsek-client";
  Millis connectTimeout{3000};
  Millis handshakeTimeout{5000};
  Millis pingInterval{1000};  // a Ping after this long with nothing sent
  Millis backoffFirst{250};   // doubling per failed attempt...
  Millis backoffMax{4000};    // ...up to this
};

class ServerLink {
 public:
  explicit ServerLink(LinkOptions options);
  /// Says Bye to the server and joins the thread.
  ~ServerLink();
  ServerLink(const ServerLink&) = delete;
  ServerLink& operator=(const ServerLink&) = delete;

  /// What to send; changes go out at once.
  OutgoingState& outgoing() { return outgoing_; }
  const OutgoingState& outgoing() const { return outgoing_; }
  /// Wakes the network thread after a change to outgoing().
  void flush() { wake_.notify(); }
  /// Events since the last call, oldest first.
  std::vector<LinkEvent> takeEvents();

 private:
  class Session;
  void run();
  void runSession();
  void post(LinkEvent event);
  void setStatus(LinkStatus status);
  /// Sleeps until `delay` passed or the link stops; false when stopping.
  bool pause(Millis delay);

  LinkOptions options_;
  OutgoingState outgoing_;
  WakeSignal wake_;
  std::atomic<bool> stopping_{false};
  std::mutex eventsMutex_;
  std::vector<LinkEvent> events_;
  uint32_t connection_ = 0;
  int failures_ = 0;         // attempts since the last Welcome
  GridDecoder gridDecoder_;  // the link thread's, with a helper of its own
  std::thread thread_;
};

}  // namespace paprsek::client
