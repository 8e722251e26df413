#pragma once
// A session's animation time: runs with the wall clock unless paused;
// clients set it and pause it through settings.

#include <chrono>

namespace paprsek::net {

class AnimationClock {
 public:
  using Clock = std::chrono::steady_clock;

  explicit AnimationClock(Clock::time_point now) : since_(now) {}

  double at(Clock::time_point now) const {
    if (paused_) return base_;
    return base_ + std::chrono::duration<double>(now - since_).count();
  }
  void set(double time, Clock::time_point now) { base_ = time, since_ = now; }
  void pause(bool paused, Clock::time_point now) {
    if (paused == paused_) return;
    base_ = at(now), since_ = now, paused_ = paused;
  }
  bool paused() const { return paused_; }

 private:
  double base_ = 0;
  Clock::time_point since_;
  bool paused_ = false;
};

}  // namespace paprsek::net
