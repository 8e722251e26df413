#include "app/replay.h"

#include <epoxy/gl.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "app/window.h"
#include "net/recording.h"
#include "view/grid_frame_view.h"
#include "view/jpeg_frame_view.h"
#include "view/screenshot.h"

namespace paprsek::client {
namespace {

using Clock = std::chrono::steady_clock;

/// CPU time of this thread: on a busy machine wall time also counts the
/// time other processes had the core.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Summary {
  std::vector<double> values;
  double percentile(double p) {
    std::sort(values.begin(), values.end());
    return values[std::min(values.size() - 1, size_t(p * double(values.size())))];
  }
  double mean() const {
    double sum = 0;
    for (double v : values) sum += v;
    return sum / double(values.size());
  }
};

/// A view per stream mode, the grid view with the recording's textures.
struct ReplayViews {
  JpegFrameView jpeg;
  GridFrameView grid;
  explicit ReplayViews(const Recording& r) {
    for (const event::TextureArrived& t : r.textures)
      grid.setTexture(t.sceneIndex, t.textureId, *t.bitmap);
  }
  FrameView& of(proto::StreamMode mode) {
    return mode == proto::StreamMode::Grid ? static_cast<FrameView&>(grid) : jpeg;
  }
};

}  // namespace

int runReplay(const ClientOptions& o) {
  Recording recording = readRecording(*o.replay);
  const std::vector<ReceivedFrame>& frames = recording.frames;
  const proto::FrameInfo& first = frames.front().info;
  Window window(first.width, first.height, o.fullscreen, false, "Paprsek replay");
  ReplayViews views(recording);
  int total = o.frames.value_or(int(frames.size()));
  Summary decode, upload, draw, all, cpuPresent, cpuDraw, cpuAll;
  int rejected = 0;
  for (int n = 0; n < total && !window.closing(); ++n) {
    const ReceivedFrame& frame = frames[size_t(n) % frames.size()];
    window.pollEvents(0);
    auto start = Clock::now();
    double cpuStart = threadCpuMs();
    FrameCost cost;
    FrameView& view = views.of(frame.mode);
    try {
      view.present(frame, cost);
    } catch (const FrameRejected& e) {
      std::fprintf(stderr, "paprsek-client: %s\n", e.what());
      ++rejected;
      continue;
    }
    auto drawStart = Clock::now();
    double cpuDrawStart = threadCpuMs();
    int w = window.framebufferWidth(), h = window.framebufferHeight();
    glViewport(0, 0, w, h);
    clearAround(view.shownRect(w, h), w, h);
    view.draw(w, h);
    glFinish();  // the software rasteriser's work counts too
    cost.drawMs = msSince(drawStart);
    double cpuEnd = threadCpuMs();
    cpuPresent.values.push_back(cpuDrawStart - cpuStart);
    cpuDraw.values.push_back(cpuEnd - cpuDrawStart);
    cpuAll.values.push_back(cpuEnd - cpuStart);
    all.values.push_back(msSince(start));
    decode.values.push_back(cost.decodeMs);
    upload.values.push_back(cost.uploadMs);
    draw.values.push_back(cost.drawMs);
    if (o.screenshot && n + 1 == total) savePng(*o.screenshot, readFramebuffer(w, h));
    window.swap();
  }
  if (all.values.empty()) {
    std::fprintf(stderr, "paprsek-client: --replay: no frame could be shown\n");
    return 1;
  }
  std::printf("replayed %zu frames of %dx%d (%d rejected)\n", all.values.size(), first.width,
              first.height, rejected);
  std::printf("%-18s %8s %8s %8s\n", "ms per frame", "mean", "p50", "p95");
  // Thread CPU time counts the rasteriser only when it runs on this thread
  // (Mesa llvmpipe with LP_NUM_THREADS=0).
  for (auto [name, s] :
       {std::pair{"decode", &decode}, std::pair{"upload", &upload}, std::pair{"draw", &draw},
        std::pair{"total", &all}, std::pair{"cpu:decode+upload", &cpuPresent},
        std::pair{"cpu:draw", &cpuDraw}, std::pair{"cpu:total", &cpuAll}})
    std::printf("%-18s %8.3f %8.3f %8.3f\n", name, s->mean(), s->percentile(0.5),
                s->percentile(0.95));
  return rejected > 0 ? 1 : 0;
}

}  // namespace paprsek::client
