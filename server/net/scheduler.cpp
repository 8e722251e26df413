#include "net/scheduler.h"

#include <algorithm>

namespace paprsek::net {

Scheduler::Scheduler(ThreadPool& pool, EncoderStage& encoder, int framesAtOnce)
    : pool_(pool), encoder_(encoder) {
  for (int i = 0; i < std::max(1, framesAtOnce); ++i) threads_.emplace_back([this] { run(); });
}

Scheduler::~Scheduler() { stop(); }

void Scheduler::add(const std::shared_ptr<StreamClient>& client) {
  {
    std::lock_guard lock(mutex_);
    clients_.push_back(client);
    ++generation_;
  }
  wake_.notify_all();
}

void Scheduler::remove(const StreamClient* client) {
  std::lock_guard lock(mutex_);
  std::erase_if(clients_, [&](const std::weak_ptr<StreamClient>& w) {
    auto c = w.lock();
    return !c || c.get() == client;
  });
}

void Scheduler::notify() {
  {
    std::lock_guard lock(mutex_);
    ++generation_;
  }
  wake_.notify_all();
}

void Scheduler::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
}

std::shared_ptr<StreamClient> Scheduler::pick(std::optional<RenderJob>& job,
                                              Clock::time_point& wakeAt) {
  std::vector<std::shared_ptr<StreamClient>> clients;
  size_t start = 0;
  {
    std::lock_guard lock(mutex_);
    std::erase_if(clients_, [](const auto& w) { return w.expired(); });
    for (const auto& w : clients_)
      if (auto c = w.lock()) clients.push_back(std::move(c));
    start = clients.empty() ? 0 : next_ % clients.size();
  }
  // Asked without the scheduler's lock: clients take their own.
  for (size_t i = 0; i < clients.size(); ++i) {
    size_t index = (start + i) % clients.size();
    job = clients[index]->takeJob(wakeAt);
    if (!job) continue;
    std::lock_guard lock(mutex_);
    next_ = index + 1;
    return clients[index];
  }
  return nullptr;
}

void Scheduler::render(const std::shared_ptr<StreamClient>& client, RenderJob job) {
  try {
    job.stats = job.renderer->render(job.request, *job.buffers, pool_, job.cancel);
  } catch (const std::exception& e) {
    client->failed(job, true, proto::ErrorCode::Internal, std::string("rendering: ") + e.what());
    return;
  } catch (...) {
    client->failed(job, true, proto::ErrorCode::Internal, "rendering failed");
    return;
  }
  if (client->rendered(job)) encoder_.push(client, std::move(job));
}

void Scheduler::run() {
  for (;;) {
    uint64_t seen = 0;
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      seen = generation_;
    }
    auto wakeAt = Clock::time_point::max();
    std::optional<RenderJob> job;
    if (auto client = pick(job, wakeAt)) {
      render(client, std::move(*job));
      continue;
    }
    std::unique_lock lock(mutex_);
    auto woken = [&] { return stopping_ || generation_ != seen; };
    if (wakeAt == Clock::time_point::max())
      wake_.wait(lock, woken);
    else
      wake_.wait_until(lock, wakeAt, woken);
  }
}

}  // namespace paprsek::net
