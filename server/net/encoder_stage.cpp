#include "net/encoder_stage.h"

#include <chrono>
#include <optional>

#include "grid/grid_codec.h"
#include "stream/jpeg_encoder.h"

namespace paprsek::net {

EncoderStage::EncoderStage(size_t capacity) : capacity_(capacity), thread_([this] { run(); }) {}

EncoderStage::~EncoderStage() { stop(); }

void EncoderStage::push(std::shared_ptr<StreamClient> client, RenderJob job) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return stopping_ || queue_.size() < capacity_; });
  if (stopping_) {
    lock.unlock();
    client->failed(job, false, proto::ErrorCode::ShuttingDown, "server stopping");
    return;
  }
  queue_.emplace_back(std::move(client), std::move(job));
  changed_.notify_all();
}

void EncoderStage::stop() {
  std::deque<Item> dropped;
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && !thread_.joinable()) return;
    stopping_ = true;
    dropped.swap(queue_);
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  for (Item& item : dropped)
    item.first->failed(item.second, false, proto::ErrorCode::ShuttingDown, "server stopping");
}

void EncoderStage::run() {
  std::vector<uint8_t> out;  // this thread's JPEG buffer, reused
  for (;;) {
    std::optional<Item> item;  // a RenderJob has no empty state
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      item.emplace(std::move(queue_.front()));
      queue_.pop_front();
    }
    changed_.notify_all();
    encode(*item, out);
  }
}

void EncoderStage::encode(Item& item, std::vector<uint8_t>& out) {
  auto& [client, job] = item;
  try {
    auto start = std::chrono::steady_clock::now();
    if (job.grid)
      out = grid::encodeGrid(job.buffers->grid);
    else
      stream::encodeJpeg420(job.buffers->image, job.jpegQuality, out);
    double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    client->encoded(job, out, ms);
  } catch (const std::exception& e) {
    client->failed(job, false, proto::ErrorCode::Internal, std::string("encoding: ") + e.what());
  } catch (...) {
    client->failed(job, false, proto::ErrorCode::Internal, "encoding failed");
  }
}

}  // namespace paprsek::net
