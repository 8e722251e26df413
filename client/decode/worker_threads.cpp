#include "decode/worker_threads.h"

#include <stdexcept>
#include <string>

namespace paprsek::client {

WorkerThreads::WorkerThreads(int helpers) {
  for (int i = 0; i < helpers; ++i) threads_.emplace_back([this, i] { serve(i + 1); });
}

WorkerThreads::~WorkerThreads() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerThreads::runErased(int parts, Erased call, void* part) {
  if (parts < 1 || parts > helpers() + 1)
    throw std::invalid_argument("WorkerThreads: " + std::to_string(parts) + " parts for " +
                                std::to_string(helpers()) + " helpers");
  {
    std::lock_guard lock(mutex_);
    call_ = call, part_ = part, parts_ = parts;
    running_ = parts - 1;
    ++job_;
  }
  if (parts > 1) wake_.notify_all();
  call(part, 0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return running_ == 0; });
}

void WorkerThreads::serve(int index) {
  uint64_t seen = 0;
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stopping_ || job_ != seen; });
    if (stopping_) return;
    seen = job_;
    if (index >= parts_) continue;
    Erased call = call_;
    void* part = part_;
    lock.unlock();
    call(part, index);
    lock.lock();
    if (--running_ == 0) done_.notify_one();
  }
}

}  // namespace paprsek::client
