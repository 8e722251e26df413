#pragma once
// Rate limit for failed token attempts, per client address: after
// `maxFailures` wrong proofs within `window`, further attempts from that
// address are refused until the oldest failure leaves the window. Bounded
// memory: at most kMaxAddresses addresses are remembered. Thread-safe.

#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <string>

namespace paprsek::net {

class AuthLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr size_t kMaxAddresses = 4096;

  AuthLimiter(int maxFailures, std::chrono::milliseconds window)
      : maxFailures_(maxFailures), window_(window) {}

  /// Zero when `address` may try now, else how long until it may.
  std::chrono::milliseconds retryAfter(const std::string& address, Clock::time_point now);
  void failed(const std::string& address, Clock::time_point now);

 private:
  void prune(Clock::time_point now);

  int maxFailures_;
  std::chrono::milliseconds window_;
  std::mutex mutex_;
  std::map<std::string, std::deque<Clock::time_point>> failures_;
};

}  // namespace paprsek::net
