#pragma once
// A small in-test TCP server that speaks the protocol from the server's
// side, byte for byte under the test's control: for what a real server
// never sends (malformed frames, refusals on cue).

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "protocol/codec.h"

namespace paprsek::test {

using Millis = std::chrono::milliseconds;

class FakeConnection {
 public:
  explicit FakeConnection(int fd) : fd_(fd) {}
  ~FakeConnection();
  FakeConnection(const FakeConnection&) = delete;
  FakeConnection& operator=(const FakeConnection&) = delete;

  void send(std::span<const uint8_t> bytes);
  /// The next client message; nothing on timeout or close.
  std::optional<proto::ClientMessage> receive(Millis timeout);
  /// Reads Hello, answers Welcome with `scenes` scenes of 64x48 cameras.
  bool handshake(Millis timeout);
  /// Client messages until one of type T arrives (others are dropped).
  template <class T>
  std::optional<T> await(Millis timeout) {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      auto m = receive(Millis(50));
      if (m)
        if (auto* t = std::get_if<T>(&*m)) return *t;
    }
    return std::nullopt;
  }

 private:
  int fd_;
  std::vector<uint8_t> buffer_;
};

class FakeServer {
 public:
  FakeServer();  // listens on 127.0.0.1, a free port
  ~FakeServer();
  uint16_t port() const { return port_; }
  /// The next client's connection; nothing on timeout.
  std::unique_ptr<FakeConnection> accept(Millis timeout);

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
};

/// A valid frame of a flat colour, as a server would send it.
proto::Frame flatFrame(uint32_t number, int width, int height, uint8_t grey);

}  // namespace paprsek::test
