#include "probe/connection.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace paprsek::probe {
namespace {

using Clock = std::chrono::steady_clock;

int remainingMs(Clock::time_point deadline) {
  auto left = std::chrono::duration_cast<Millis>(deadline - Clock::now()).count();
  return left < 0 ? 0 : int(left);
}

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

/// Connects one address without blocking past the deadline.
int connectOne(const addrinfo* a, Clock::time_point deadline, int receiveBuffer) {
  int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
  if (fd < 0) return -1;
  // Before connect, so the advertised window follows it.
  if (receiveBuffer > 0)
    setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receiveBuffer, sizeof receiveBuffer);
  int flags = fcntl(fd, F_GETFL, 0);
  fcntl(fd, F_SETFL, flags | O_NONBLOCK);
  int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
  if (rc != 0 && errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    int error = 0;
    socklen_t length = sizeof error;
    if (::poll(&p, 1, remainingMs(deadline)) == 1 &&
        getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length) == 0 && error == 0)
      rc = 0;
    else
      errno = error ? error : ETIMEDOUT;
  }
  if (rc != 0) {
    int saved = errno;
    ::close(fd);
    errno = saved;
    return -1;
  }
  fcntl(fd, F_SETFL, flags);
  int one = 1;  // camera and ack messages are small: no Nagle delay
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fd;
}

}  // namespace

Connection::Connection(const std::string& host, uint16_t port, Millis timeout, int receiveBuffer) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  std::string where = host + ":" + std::to_string(port);
  if (int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); rc != 0)
    throw ConnectionError(where + ": " + gai_strerror(rc));
  auto deadline = Clock::now() + timeout;
  for (addrinfo* a = found; a && fd_ < 0; a = a->ai_next)
    fd_ = connectOne(a, deadline, receiveBuffer);
  int saved = errno;
  freeaddrinfo(found);
  errno = saved;
  if (fd_ < 0) throw ConnectionError(errnoText("cannot connect to " + where));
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
