#pragma once
// Shares the render threads between clients: picks round-robin among the
// clients that have a credit and something new to show, renders the frame
// on the whole pool, then hands it to the encoder stage and moves on.
// Frames of different clients may be rendered at once (at most one per
// client): a frame's serial steps (set-up, the subsampler's levels) then
// leave no core idle, since another frame's tiles fill it.

#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "net/encoder_stage.h"
#include "net/render_job.h"
#include "render/core/thread_pool.h"

namespace paprsek::net {

class Scheduler {
 public:
  /// `framesAtOnce`: frames rendered concurrently, each on the shared pool.
  Scheduler(ThreadPool& pool, EncoderStage& encoder, int framesAtOnce);
  ~Scheduler();
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  /// Clients are held weakly: one that goes away is skipped and forgotten.
  void add(const std::shared_ptr<StreamClient>& client);
  void remove(const StreamClient* client);
  /// Something changed for some client (input, an ack, a finished encode).
  void notify();
  /// Returns after the frames being rendered (cancelled by their clients'
  /// close) are done; no frame starts after.
  void stop();

 private:
  void run();
  /// The next client with a job, round-robin; its job in `job`.
  std::shared_ptr<StreamClient> pick(std::optional<RenderJob>& job, Clock::time_point& wakeAt);
  void render(const std::shared_ptr<StreamClient>& client, RenderJob job);

  ThreadPool& pool_;
  EncoderStage& encoder_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::weak_ptr<StreamClient>> clients_;
  size_t next_ = 0;          // round-robin position
  uint64_t generation_ = 0;  // bumped by notify(), so no wake-up is lost
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace paprsek::net
