#pragma once
// A connected TCP socket (POSIX, TCP_NODELAY) for the network thread: whole
// writes out, whatever has arrived in. Non-blocking reads are driven by
// poll() together with a wake-up descriptor, so the thread sleeps until the
// server sends or the window has something to send.

#include <chrono>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace paprsek::client {

using Millis = std::chrono::milliseconds;

/// The connection failed or the server closed it; what() says which.
class ConnectionLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TcpSocket {
 public:
  /// Connects within `timeout`; throws ConnectionLost naming host and port.
  TcpSocket(const std::string& host, uint16_t port, Millis timeout);
  ~TcpSocket();
  TcpSocket(const TcpSocket&) = delete;
  TcpSocket& operator=(const TcpSocket&) = delete;

  /// Writes all bytes (blocking; messages to the server are small).
  void sendAll(std::span<const uint8_t> bytes);
  /// Reads what is available into `out`; 0 when nothing is. Throws
  /// ConnectionLost when the server closed.
  size_t receiveSome(std::span<uint8_t> out);
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

/// An eventfd another thread signals to wake a poll() on the network thread.
class WakeSignal {
 public:
  WakeSignal();
  ~WakeSignal();
  WakeSignal(const WakeSignal&) = delete;
  WakeSignal& operator=(const WakeSignal&) = delete;
  void notify();
  /// Clears pending notifications.
  void drain();
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

/// Waits until `socket` is readable or `wake` is signalled, at most
/// `timeout`. Returns true when the socket is readable.
bool waitReadable(const TcpSocket* socket, const WakeSignal& wake, Millis timeout);

}  // namespace paprsek::client
