#include "net/tcp_connect.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace paprsek::net {
namespace {

using Clock = std::chrono::steady_clock;

int remainingMs(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left < 0 ? 0 : int(left);
}

/// A non-blocking connect to one address, bounded by the deadline. -1 and
/// errno on failure.
int connectOne(const addrinfo* a, Clock::time_point deadline, const ConnectOptions& options) {
  const int fd =
      ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
  if (fd < 0) return -1;
  if (options.receiveBuffer > 0)
    setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &options.receiveBuffer, sizeof options.receiveBuffer);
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
    const int saved = errno;
    ::close(fd);
    errno = saved;
    return -1;
  }
  if (!options.nonBlocking) fcntl(fd, F_SETFL, fcntl(fd, F_GETFL, 0) & ~O_NONBLOCK);
  int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fd;
}

}  // namespace

int connectTcp(const std::string& host, uint16_t port, std::chrono::milliseconds timeout,
               ConnectOptions options) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string where = host + ":" + std::to_string(port);
  if (int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); rc != 0)
    throw ConnectFailed(where + ": " + gai_strerror(rc));
  const auto deadline = Clock::now() + timeout;
  int fd = -1, error = ECONNREFUSED;
  for (addrinfo* a = found; a && fd < 0; a = a->ai_next) {
    fd = connectOne(a, deadline, options);
    if (fd < 0) error = errno;
  }
  freeaddrinfo(found);
  if (fd < 0) throw ConnectFailed("cannot connect to " + where + ": " + std::strerror(error));
  return fd;
}

}  // namespace paprsek::net
