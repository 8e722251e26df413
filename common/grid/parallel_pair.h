#pragma once
// Two jobs that may run at once: how a caller lends the grid decoder a
// second thread. The decoder splits its work into pairs of independent
// parts (grid_codec.h); a caller without threads to spare runs them one
// after the other.

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace paprsek::grid {

class ParallelPair {
 public:
  virtual ~ParallelPair() = default;
  /// Runs first() and second(), possibly at once, and returns when both
  /// have run. Neither throws (runBoth below keeps their exceptions).
  virtual void run(const std::function<void()>& first, const std::function<void()>& second) = 0;
};

/// One after the other, on the caller's thread.
class SerialPair final : public ParallelPair {
 public:
  void run(const std::function<void()>& first, const std::function<void()>& second) override {
    first();
    second();
  }
};

/// The first on the caller's thread, the second on a thread kept for it:
/// no thread is made per pair. One caller at a time.
class ThreadPair final : public ParallelPair {
 public:
  ThreadPair();
  ~ThreadPair() override;
  ThreadPair(const ThreadPair&) = delete;
  ThreadPair& operator=(const ThreadPair&) = delete;
  void run(const std::function<void()>& first, const std::function<void()>& second) override;

 private:
  void serve();

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void()>* second_ = nullptr;  // the job waiting or running
  bool stopping_ = false;
  std::thread helper_;  // last: started once the rest is set
};

/// Runs both through `pair`, then rethrows what first() threw, if anything,
/// else what second() threw: the error a serial run would have met first
/// when second()'s input follows first()'s.
template <class First, class Second>
void runBoth(ParallelPair& pair, First&& first, Second&& second) {
  std::exception_ptr firstError, secondError;
  pair.run(
      [&] {
        try {
          first();
        } catch (...) {
          firstError = std::current_exception();
        }
      },
      [&] {
        try {
          second();
        } catch (...) {
          secondError = std::current_exception();
        }
      });
  if (firstError) std::rethrow_exception(firstError);
  if (secondError) std::rethrow_exception(secondError);
}

}  // namespace paprsek::grid
