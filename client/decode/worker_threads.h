#pragma once
// A few threads kept for splitting one job into parts that run at once
// (the bands of a JPEG): the caller runs part 0 and waits for the rest, so
// no thread is made or allocation done per job.

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace paprsek::client {

class WorkerThreads {
 public:
  /// `helpers` threads besides the caller's.
  explicit WorkerThreads(int helpers);
  ~WorkerThreads();
  WorkerThreads(const WorkerThreads&) = delete;
  WorkerThreads& operator=(const WorkerThreads&) = delete;

  int helpers() const { return int(threads_.size()); }

  /// Runs part(i) for i in [0, parts), part 0 on this thread, and returns
  /// when all have run. parts <= helpers() + 1; `part` must not throw.
  template <class Part>
  void run(int parts, Part& part) {
    runErased(
        parts, [](void* p, int i) { (*static_cast<Part*>(p))(i); }, &part);
  }

 private:
  using Erased = void (*)(void*, int);
  void runErased(int parts, Erased call, void* part);
  void serve(int index);

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  Erased call_ = nullptr;
  void* part_ = nullptr;
  int parts_ = 0, running_ = 0;
  uint64_t job_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace paprsek::client
