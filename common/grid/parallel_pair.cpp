#include "grid/parallel_pair.h"

namespace paprsek::grid {

ThreadPair::ThreadPair() : helper_([this] { serve(); }) {}

ThreadPair::~ThreadPair() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  helper_.join();
}

void ThreadPair::run(const std::function<void()>& first, const std::function<void()>& second) {
  {
    std::lock_guard lock(mutex_);
    second_ = &second;
  }
  wake_.notify_one();
  first();
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return second_ == nullptr; });
}

void ThreadPair::serve() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || second_ != nullptr; });
    if (stopping_) return;
    const std::function<void()>* job = second_;
    lock.unlock();
    (*job)();
    lock.lock();
    second_ = nullptr;
    done_.notify_one();
  }
}

}  // namespace paprsek::grid
