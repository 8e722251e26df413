#include "net/tcp_socket.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "net/tcp_connect.h"

namespace paprsek::client {
namespace {

std::string errnoText(const std::string& what, int error) {
  return what + ": " + std::strerror(error);
}

}  // namespace

TcpSocket::TcpSocket(const std::string& host, uint16_t port, Millis timeout) {
  try {
    fd_ = net::connectTcp(host, port, timeout, {.nonBlocking = true});
  } catch (const net::ConnectFailed& e) {
    throw ConnectionLost(e.what());
  }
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
