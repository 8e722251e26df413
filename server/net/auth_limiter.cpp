#include "net/auth_limiter.h"

namespace paprsek::net {

void AuthLimiter::prune(Clock::time_point now) {
  for (auto it = failures_.begin(); it != failures_.end();) {
    auto& times = it->second;
    while (!times.empty() && now - times.front() >= window_) times.pop_front();
    it = times.empty() ? failures_.erase(it) : std::next(it);
  }
}

std::chrono::milliseconds AuthLimiter::retryAfter(const std::string& address,
                                                  Clock::time_point now) {
  std::lock_guard lock(mutex_);
  prune(now);
  auto it = failures_.find(address);
  if (it == failures_.end() || int(it->second.size()) < maxFailures_)
    return std::chrono::milliseconds(0);
  auto wait = it->second.front() + window_ - now;
  return std::chrono::ceil<std::chrono::milliseconds>(wait);
}

void AuthLimiter::failed(const std::string& address, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  prune(now);
  if (failures_.size() >= kMaxAddresses && !failures_.count(address)) {
    // Too many addresses failing at once: forget the one with the oldest
    // failure, so memory stays bounded.
    auto oldest = failures_.begin();
    for (auto it = failures_.begin(); it != failures_.end(); ++it)
      if (it->second.front() < oldest->second.front()) oldest = it;
    failures_.erase(oldest);
  }
  auto& times = failures_[address];
  times.push_back(now);
  while (int(times.size()) > maxFailures_) times.pop_front();
}

}  // namespace paprsek::net
