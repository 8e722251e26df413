#pragma once
// The render threads. Every renderer call runs its tiles on a pool that the
// caller owns, so many frames (many clients) can share one set of threads.

#include <cstddef>
#include <functional>
#include <memory>

namespace paprsek {

class ThreadPool {
 public:
  virtual ~ThreadPool() = default;
  virtual int threadCount() const = 0;
  /// Runs body(i) for every i in [0, count), spread over the pool's threads,
  /// and returns when all are done. The calling thread may take part.
  /// Bodies must not throw.
  virtual void parallelFor(size_t count, const std::function<void(size_t)>& body) = 0;
};

enum class PoolBackend { Default, Tbb, StdThread };

/// A pool of `threads` threads (0: one per hardware thread). Default is
/// oneTBB, or std::thread where the build says so (ThreadSanitizer builds:
/// Debian's oneTBB is not instrumented).
std::unique_ptr<ThreadPool> makeThreadPool(int threads, PoolBackend backend = PoolBackend::Default);

}  // namespace paprsek
