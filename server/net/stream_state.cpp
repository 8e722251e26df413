#include "net/stream_state.h"

#include <algorithm>

#include "net/refinement.h"
#include "net/wire_convert.h"
#include "protocol/codec.h"
#include "protocol/stats.h"

namespace paprsek::net {

using proto::FrameKind;

// How often a grid client waiting for its scene's assets to be built asks again.
constexpr auto kAssetPoll = std::chrono::milliseconds(20);

StreamState::StreamState(const SceneCatalog& catalog, const std::atomic<int>& clients, size_t scene,
                         Clock::time_point now)
    : catalog_(catalog), clients_(clients), scene_(scene), clock_(now), lastChange_(now) {}

proto::SessionSettings StreamState::settings() const {
  std::lock_guard lock(mutex_);
  return settings_;
}

size_t StreamState::sceneIndex() const {
  std::lock_guard lock(mutex_);
  return scene_;
}

void StreamState::changed(Clock::time_point now, bool config) {
  ++changeVersion_;
  if (config) ++configVersion_;
  lastChange_ = now;
  draftTaken_ = false;
  refinedTo_ = FrameKind::Draft;
  if (rendering_ && (config || renderingKind_ != FrameKind::Draft)) cancel_.cancel();
}

void StreamState::setCamera(const proto::SetCamera& m, const Camera& camera,
                            Clock::time_point now) {
  std::lock_guard lock(mutex_);
  camera_ = camera;
  cameraSequence_ = m.sequence;
  clientTimeUs_ = m.clientTimeUs;
  changed(now, false);
}

void StreamState::setSettings(uint32_t sequence, const proto::SessionSettings& s,
                              std::optional<double> animationTime, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  clock_.pause(s.animationPaused, now);
  if (animationTime) clock_.set(*animationTime, now);
  settings_ = s;
  settingsSequence_ = sequence;
  changed(now, true);
}

void StreamState::selectScene(size_t index, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  if (index != scene_) assetsSent_.reset();  // a scene switch sends them again
  scene_ = index;
  changed(now, true);
}

bool StreamState::ack(uint32_t frameNumber) {
  std::lock_guard lock(mutex_);
  auto it = std::find(unacked_.begin(), unacked_.end(), frameNumber);
  if (it == unacked_.end()) return false;
  unacked_.erase(it);
  ++credits_;
  return true;
}

void StreamState::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  cancel_.cancel();
}

bool StreamState::animating() const { return !clock_.paused() && catalog_.at(scene_).animated; }

std::optional<FrameKind> StreamState::dueKind(Clock::time_point now,
                                              Clock::time_point& wakeAt) const {
  if (!draftTaken_ || animating()) return FrameKind::Draft;
  if (!settings_.refinement || refinedTo_ == FrameKind::AntiAliased) return std::nullopt;
  auto due = lastChange_ + std::chrono::milliseconds(settings_.refineDelayMs);
  if (now < due) {
    wakeAt = std::min(wakeAt, due);
    return std::nullopt;
  }
  return nextRefinement(refinedTo_);
}

std::optional<RenderJob> StreamState::takeJob(Clock::time_point& wakeAt) {
  std::lock_guard lock(mutex_);
  // Read under the lock: a time read before it could be older than that
  // of a job another scheduler thread took meanwhile (the animation would
  // step back).
  const Clock::time_point now = Clock::now();
  if (closed_ || !camera_ || rendering_ || credits_ == 0) return std::nullopt;
  auto free = std::find(busy_.begin(), busy_.end(), false);
  if (free == busy_.end()) return std::nullopt;
  std::optional<FrameKind> kind = dueKind(now, wakeAt);
  if (!kind) return std::nullopt;
  if (isGridJob(*kind) && !gridAssetsReady()) {
    wakeAt = std::min(wakeAt, now + kAssetPoll);
    return std::nullopt;
  }
  return makeJob(*kind, int(free - busy_.begin()), now);
}

bool StreamState::isGridJob(FrameKind kind) const {
  return kind == FrameKind::Draft && settings_.streamMode == proto::StreamMode::Grid;
}

bool StreamState::gridAssetsReady() const {
  const CatalogScene& entry = catalog_.at(scene_);
  return entry.assets->ready(entry.scene, uint16_t(scene_));
}

RenderJob StreamState::makeJob(FrameKind kind, int buffer, Clock::time_point now) {
  const CatalogScene& entry = catalog_.at(scene_);
  if (!renderer_ || rendererScene_ != scene_) {
    renderer_ = std::make_unique<Renderer>(entry.scene);
    rendererScene_ = scene_;
  }
  RenderSettings rs = refinedSettings(toRenderSettings(settings_, *entry.scene), kind);
  double time = clock_.at(now);
  RenderJob job(FrameRequest{*camera_, rs, time});
  job.info = {nextFrame_++,
              cameraSequence_,
              settingsSequence_,
              clientTimeUs_,
              kind,
              uint16_t(scene_),
              uint16_t(rs.width),
              uint16_t(rs.height),
              time,
              0,
              0};
  job.jpegQuality = refinedJpegQuality(settings_.jpegQuality, kind);
  job.grid = isGridJob(kind);
  job.changeVersion = changeVersion_;
  job.configVersion = configVersion_;
  job.renderer = renderer_.get();
  job.buffers = &buffers_[size_t(buffer)];
  job.bufferIndex = buffer;
  job.cancel = &cancel_;

  cancel_.reset();
  rendering_ = true;
  renderingKind_ = kind;
  busy_[size_t(buffer)] = true;
  --credits_;
  if (kind == FrameKind::Draft)
    draftTaken_ = true;
  else
    refinedTo_ = kind;
  return job;
}

bool StreamState::rendered(RenderJob& job) {
  std::lock_guard lock(mutex_);
  rendering_ = false;
  bool stale = closed_ || job.stats.cancelled || job.configVersion != configVersion_ ||
               (job.info.kind != FrameKind::Draft && job.changeVersion != changeVersion_);
  if (stale) {
    drop(job);
    return false;
  }
  job.info.renderMs = float(job.stats.totalMs);
  return true;
}

std::optional<FinishedFrame> StreamState::finishFrame(RenderJob& job,
                                                      std::span<const uint8_t> encoded,
                                                      double encodeMs) {
  job.info.encodeMs = float(encodeMs);
  FinishedFrame out;
  // Looked up before anything changes: the first use builds them and may throw.
  SharedBytes assets;
  if (job.grid) {
    const CatalogScene& entry = catalog_.at(job.info.sceneIndex);
    assets = entry.assets->get(*entry.scene, job.info.sceneIndex);
  }
  out.frame =
      job.grid ? proto::encodeGridFrame(job.info, encoded) : proto::encodeFrame(job.info, encoded);
  std::lock_guard lock(mutex_);
  if (job.info.number < newestSent_) {
    // Overtaken: two scheduler threads handed their frames to the encoder
    // in the other order. Sent now, it would take the picture (and the
    // animation) back a frame.
    drop(job);
    return std::nullopt;
  }
  busy_[size_t(job.bufferIndex)] = false;
  if (closed_) return std::nullopt;
  newestSent_ = job.info.number;
  if (assets && assetsSent_ != job.info.sceneIndex) {
    assetsSent_ = job.info.sceneIndex;
    if (!assets->empty()) out.assets = std::move(assets);
  }
  unacked_.push_back(job.info.number);
  out.stats = statsMessage(job, out.frame.size(), out.assets ? out.assets->size() : 0);
  return out;
}

void StreamState::abandon(const RenderJob& job, bool duringRender) {
  std::lock_guard lock(mutex_);
  if (duringRender) rendering_ = false;
  drop(job);
}

void StreamState::drop(const RenderJob& job) {
  busy_[size_t(job.bufferIndex)] = false;
  ++credits_;
  ++dropped_;
}

namespace {

using proto::StatKey;

proto::StatEntry statEntry(StatKey key, proto::Value v) { return {uint16_t(key), v}; }
proto::Value count(uint64_t v) { return proto::Value(int64_t(v)); }

void addGridStats(std::vector<proto::StatEntry>& out, const SubsampleSettings& grid,
                  const SubsampleStats& s) {
  size_t cells = 0;
  for (size_t n : s.cellsByFill) cells += n;
  out.push_back(statEntry(StatKey::GridWidth, int64_t(grid.gridWidth)));
  out.push_back(statEntry(StatKey::GridHeight, int64_t(grid.gridHeight)));
  out.push_back(statEntry(StatKey::GridDepth, int64_t(grid.depth)));
  out.push_back(statEntry(StatKey::GridSamples, count(s.samples)));
  out.push_back(statEntry(StatKey::GridCells, count(cells)));
  out.push_back(statEntry(StatKey::GridTracedPixels, count(s.pixelsTraced)));
}

}  // namespace

std::vector<uint8_t> StreamState::statsMessage(const RenderJob& job, size_t frameBytes,
                                               size_t assetBytes) const {
  const FrameStats& s = job.stats;
  const RenderSettings& rs = job.request.settings;
  proto::Stats m{
      job.info.number,
      {statEntry(StatKey::PrimaryRays, count(s.counters.primaryRays)),
       statEntry(StatKey::ShadowRays, count(s.counters.shadowRays)),
       statEntry(StatKey::ReflectionRays, count(s.counters.reflectionRays)),
       statEntry(StatKey::RefractionRays, count(s.counters.refractionRays)),
       statEntry(StatKey::IntersectionTests, count(s.counters.intersectionTests)),
       statEntry(StatKey::PrecomputeMs, s.precomputeMs), statEntry(StatKey::TraceMs, s.traceMs),
       statEntry(StatKey::RenderMs, s.totalMs),
       statEntry(StatKey::EncodeMs, double(job.info.encodeMs)),
       statEntry(StatKey::SamplesPerAxis, int64_t(rs.samplesPerAxis)),
       statEntry(StatKey::MaxDepth, int64_t(rs.maxDepth)), statEntry(StatKey::Shadows, rs.shadows),
       statEntry(StatKey::JpegQuality, int64_t(job.jpegQuality)),
       statEntry(StatKey::FramesDropped, count(dropped_)),
       statEntry(StatKey::Clients, int64_t(clients_.load())),
       statEntry(StatKey::FrameBytes, count(frameBytes)),
       statEntry(StatKey::AssetBytes, count(assetBytes)),
       statEntry(StatKey::StreamMode, int64_t(job.grid ? 1 : 0))}};
  if (s.subsample) addGridStats(m.entries, rs.subsample, *s.subsample);
  return proto::encode(m);
}

}  // namespace paprsek::net
