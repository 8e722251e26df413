#pragma once
// The sessions a server has open: counted for --max-clients and the
// statistics, walked at shutdown. Thread-safe.

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

namespace paprsek::net {

class Session;

class SessionRegistry {
 public:
  void add(const std::shared_ptr<Session>& s) {
    std::lock_guard lock(mutex_);
    sessions_.push_back(s);
    count_.store(int(sessions_.size()));
  }
  void remove(const Session* s) {
    std::lock_guard lock(mutex_);
    std::erase_if(sessions_, [&](const auto& w) {
      auto p = w.lock();
      return !p || p.get() == s;
    });
    count_.store(int(sessions_.size()));
  }
  std::vector<std::shared_ptr<Session>> all() const {
    std::lock_guard lock(mutex_);
    std::vector<std::shared_ptr<Session>> out;
    for (const auto& w : sessions_)
      if (auto p = w.lock()) out.push_back(std::move(p));
    return out;
  }
  /// Open sessions, handshaking ones included.
  const std::atomic<int>& count() const { return count_; }

 private:
  mutable std::mutex mutex_;
  std::vector<std::weak_ptr<Session>> sessions_;
  std::atomic<int> count_{0};
};

}  // namespace paprsek::net
