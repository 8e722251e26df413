#include "render/core/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace paprsek {
namespace {

int hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

/// oneTBB: an arena of the requested size; concurrent callers share it.
class TbbPool final : public ThreadPool {
 public:
  explicit TbbPool(int threads) : arena_(threads), threads_(threads) {}
  int threadCount() const override { return threads_; }
  void parallelFor(size_t count, const std::function<void(size_t)>& body) override {
    arena_.execute([&] {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 1), [&](const auto& range) {
        for (size_t i = range.begin(); i != range.end(); ++i) body(i);
      });
    });
  }

 private:
  tbb::task_arena arena_;
  int threads_;
};

/// Plain std::thread workers pulling indices from a queue of jobs. Used where
/// oneTBB cannot be (ThreadSanitizer builds). Callers help with their own job.
class StdThreadPool final : public ThreadPool {
 public:
  explicit StdThreadPool(int threads) : threads_(threads) {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { workLoop(); });
  }
  ~StdThreadPool() override {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }
  int threadCount() const override { return threads_; }

  void parallelFor(size_t count, const std::function<void(size_t)>& body) override {
    if (count == 0) return;
    auto job = std::make_shared<Job>(count, body);
    {
      std::lock_guard lock(mutex_);
      jobs_.push_back(job);
    }
    wake_.notify_all();
    runIndices(*job);
    std::unique_lock lock(mutex_);
    std::erase(jobs_, job);
    job->finished.wait(lock, [&] { return job->done == job->count; });
  }

 private:
  struct Job {
    Job(size_t n, const std::function<void(size_t)>& b) : count(n), body(b) {}
    size_t count;
    const std::function<void(size_t)>& body;
    std::atomic<size_t> next{0};
    size_t done = 0;  // guarded by the pool's mutex
    std::condition_variable finished;
  };

  void runIndices(Job& job) {
    size_t ran = 0;
    for (size_t i; (i = job.next.fetch_add(1)) < job.count; ++ran) job.body(i);
    if (ran == 0) return;
    std::lock_guard lock(mutex_);
    job.done += ran;
    if (job.done == job.count) job.finished.notify_all();
  }

  void workLoop() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || hasWork(); });
      if (stopping_) return;
      std::shared_ptr<Job> job = *std::find_if(
          jobs_.begin(), jobs_.end(), [](const auto& j) { return j->next.load() < j->count; });
      lock.unlock();
      runIndices(*job);
      lock.lock();
    }
  }

  bool hasWork() const {
    return std::any_of(jobs_.begin(), jobs_.end(),
                       [](const auto& j) { return j->next.load() < j->count; });
  }

  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<Job>> jobs_;
  bool stopping_ = false;
};

}  // namespace

std::unique_ptr<ThreadPool> makeThreadPool(int threads, PoolBackend backend) {
  if (threads <= 0) threads = hardwareThreads();
  if (backend == PoolBackend::Default) {
#ifdef PAPRSEK_STD_THREAD_POOL
    backend = PoolBackend::StdThread;
#else
    backend = PoolBackend::Tbb;
#endif
  }
  if (backend == PoolBackend::StdThread) return std::make_unique<StdThreadPool>(threads);
  return std::make_unique<TbbPool>(threads);
}

}  // namespace paprsek
