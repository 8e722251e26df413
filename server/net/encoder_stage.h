#pragma once
// The encoding stage: a thread that compresses rendered frames (JPEG, or
// the grid's wire form for grid mode drafts) while the scheduler renders
// the next one, fed through a small bounded queue (the
// scheduler waits when it is full, so nothing piles up).

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "net/render_job.h"

namespace paprsek::net {

class EncoderStage {
 public:
  explicit EncoderStage(size_t capacity = 2);
  ~EncoderStage();
  EncoderStage(const EncoderStage&) = delete;
  EncoderStage& operator=(const EncoderStage&) = delete;

  /// Queues a rendered job, waiting while the queue is full. After stop()
  /// the job is handed back to the client as failed.
  void push(std::shared_ptr<StreamClient> client, RenderJob job);
  /// Finishes the job being encoded, drops the queued ones, joins.
  void stop();

 private:
  using Item = std::pair<std::shared_ptr<StreamClient>, RenderJob>;
  void run();
  static void encode(Item& item, std::vector<uint8_t>& out);

  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> queue_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace paprsek::net
