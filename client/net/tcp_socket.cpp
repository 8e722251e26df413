#include "net/tcp_socket.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace paprsek::client {
namespace {

using Clock = std::chrono::steady_clock;

int remainingMs(Clock::time_point deadline) {
  auto left = std::chrono::duration_cast<Millis>(deadline - Clock::now()).count();
  return left < 0 ? 0 : int(left);
}

std::string errnoText(const std::string& what, int error) {
  return what + ": " + std::strerror(error);
}

/// A non-blocking connect to one address, bounded by the deadline; the
/// descriptor stays non-blocking. -1 and errno on failure.
int connectOne(const addrinfo* a, Clock::time_point deadline) {
  int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
  if (fd < 0) return -1;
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
  int one = 1;  // camera and ack messages are small: no Nagle delay
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fd;
}

}  // namespace

TcpSocket::TcpSocket(const std::string& host, uint16_t port, Millis timeout) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  std::string where = host + ":" + std::to_string(port);
  if (int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); rc != 0)
    throw ConnectionLost(where + ": " + gai_strerror(rc));
  auto deadline = Clock::now() + timeout;
  int error = ECONNREFUSED;
  for (addrinfo* a = found; a && fd_ < 0; a = a->ai_next) {
    fd_ = connectOne(a, deadline);
    if (fd_ < 0) error = errno;
  }
  freeaddrinfo(found);
  if (fd_ < 0) throw ConnectionLost(errnoText("cannot connect to " + where, error));
}

TcpSocket::~TcpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

void TcpSocket::sendAll(std::span<const uint8_t> bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 5000) != 1) throw ConnectionLost("send: the server stopped reading");
      continue;
    }
    if (n <= 0) throw ConnectionLost(errnoText("send", errno));
    sent += size_t(n);
  }
}

size_t TcpSocket::receiveSome(std::span<uint8_t> out) {
  for (;;) {
    ssize_t n = ::recv(fd_, out.data(), out.size(), 0);
    if (n > 0) return size_t(n);
    if (n == 0) throw ConnectionLost("the server closed the connection");
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;
    throw ConnectionLost(errnoText("recv", errno));
  }
}

WakeSignal::WakeSignal() : fd_(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)) {
  if (fd_ < 0) throw std::runtime_error(errnoText("eventfd", errno));
}

WakeSignal::~WakeSignal() { ::close(fd_); }

void WakeSignal::notify() {
  uint64_t one = 1;
  [[maybe_unused]] ssize_t n = ::write(fd_, &one, sizeof one);
}

void WakeSignal::drain() {
  uint64_t count = 0;
  [[maybe_unused]] ssize_t n = ::read(fd_, &count, sizeof count);
}

bool waitReadable(const TcpSocket* socket, const WakeSignal& wake, Millis timeout) {
  pollfd p[2] = {{wake.fd(), POLLIN, 0}, {socket ? socket->fd() : -1, POLLIN, 0}};
  int rc = ::poll(p, socket ? 2 : 1, int(timeout.count()));
  if (rc <= 0) return false;
  return socket && (p[1].revents & (POLLIN | POLLHUP | POLLERR));
}

}  // namespace paprsek::client
