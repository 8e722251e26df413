// StreamState in-process: the order in which rendered frames go out.

#include "net/stream_state.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

namespace paprsek::net {
namespace {

class StreamOrder : public ::testing::Test {
 protected:
  StreamOrder()
      : catalog_(SceneCatalog::load(PAPRSEK_SOURCE_DIR "/scenes", "mirrors")),
        stream_(catalog_, clients_, catalog_.initialIndex(), Clock::now()) {
    proto::SetCamera m;
    m.sequence = 1;
    stream_.setCamera(m, *Camera::lookAt({0, 2, 8}, {0, 1, 0}, {0, 1, 0}, 60), Clock::now());
  }

  /// The next job, as the scheduler takes and renders it (not run here).
  RenderJob takeRendered() {
    auto wakeAt = Clock::time_point::max();
    std::optional<RenderJob> job = stream_.takeJob(wakeAt);
    if (!job) throw std::runtime_error("no job to take");
    EXPECT_TRUE(stream_.rendered(*job));
    return std::move(*job);
  }

  bool sent(RenderJob& job) {
    const uint8_t jpeg[4] = {0xff, 0xd8, 0xff, 0xd9};
    return stream_.finishFrame(job, jpeg, 0.1).has_value();
  }

  std::atomic<int> clients_{1};
  SceneCatalog catalog_;
  StreamState stream_;
};

TEST_F(StreamOrder, AFrameOvertakenOnItsWayToTheEncoderIsDropped) {
  RenderJob first = takeRendered();
  RenderJob second = takeRendered();
  ASSERT_LT(first.info.number, second.info.number);
  // The scheduler thread of the first frame was held up: the second
  // reaches the encoder first.
  EXPECT_TRUE(sent(second));
  EXPECT_FALSE(sent(first)) << "an older frame after a newer one";
  // Its credit came back: with the second unacknowledged, one more job.
  RenderJob third = takeRendered();
  EXPECT_GT(third.info.number, second.info.number);
  EXPECT_TRUE(sent(third));
}

TEST_F(StreamOrder, FramesInOrderAllGoOut) {
  RenderJob first = takeRendered();
  EXPECT_TRUE(sent(first));
  RenderJob second = takeRendered();
  EXPECT_TRUE(sent(second));
  EXPECT_LT(first.info.number, second.info.number);
}

}  // namespace
}  // namespace paprsek::net
