#include "probe/connection.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "net/tcp_connect.h"

namespace paprsek::probe {
namespace {

using Clock = std::chrono::steady_clock;

int remainingMs(Clock::time_point deadline) {
  auto left = std::chrono::duration_cast<Millis>(deadline - Clock::now()).count();
  return left < 0 ? 0 : int(left);
}

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace

Connection::Connection(const std::string& host, uint16_t port, Millis timeout, int receiveBuffer) {
  try {
    fd_ = net::connectTcp(host, port, timeout, {.receiveBuffer = receiveBuffer});
  } catch (const net::ConnectFailed& e) {
    throw ConnectionError(e.what());
  }
}

Connection::~Connection() {
  if (fd_ >= 0) ::close(fd_);
}

Connection::Connection(Connection&& other) noexcept
    : fd_(other.fd_), buffer_(std::move(other.buffer_)), bytesReceived_(other.bytesReceived_) {
  other.fd_ = -1;
}

void Connection::send(std::span<const uint8_t> bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw ConnectionError(errnoText("send"));
    sent += size_t(n);
  }
}

void Connection::shutdownSend() { ::shutdown(fd_, SHUT_WR); }

bool Connection::fill(Millis timeout) {
  pollfd p{fd_, POLLIN, 0};
  int rc = ::poll(&p, 1, int(timeout.count()));
  if (rc < 0 && errno != EINTR) throw ConnectionError(errnoText("poll"));
  if (rc <= 0) return false;
  uint8_t chunk[64 * 1024];
  ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
  if (n < 0 && errno == EINTR) return true;
  if (n < 0) throw ConnectionError(errnoText("recv"));
  if (n == 0) throw ConnectionError("the server closed the connection");
  buffer_.insert(buffer_.end(), chunk, chunk + n);
  bytesReceived_ += uint64_t(n);
  return true;
}

std::optional<proto::ServerMessage> Connection::takeMessage() {
  if (buffer_.size() < proto::kHeaderSize) return std::nullopt;
  auto header = proto::parseHeader(
      std::span<const uint8_t, proto::kHeaderSize>(buffer_.data(), proto::kHeaderSize));
  // Checked against the type's cap before waiting for (and buffering) more.
  const auto& info = proto::checkHeader(header, proto::Direction::ServerToClient);
  uint64_t total = uint64_t(proto::kHeaderSize) + header.length;
  if (buffer_.size() < total) {
    buffer_.reserve(size_t(total));
    return std::nullopt;
  }
  auto payload = std::span<const uint8_t>(buffer_).subspan(proto::kHeaderSize, header.length);
  proto::ServerMessage message = proto::decodeServerMessage(info.type, payload);
  buffer_.erase(buffer_.begin(), buffer_.begin() + std::ptrdiff_t(total));
  return message;
}

std::optional<proto::ServerMessage> Connection::receive(Millis timeout) {
  auto deadline = Clock::now() + timeout;
  for (;;) {
    if (auto message = takeMessage()) return message;
    if (!fill(Millis(remainingMs(deadline))) && Clock::now() >= deadline) return std::nullopt;
  }
}

bool Connection::waitForClose(Millis timeout) {
  auto deadline = Clock::now() + timeout;
  try {
    while (Clock::now() < deadline) {
      buffer_.clear();
      fill(Millis(remainingMs(deadline)));
    }
  } catch (const ConnectionError&) {
    return true;
  }
  return false;
}

}  // namespace paprsek::probe
