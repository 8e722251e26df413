#include "net/wire_convert.h"

namespace paprsek::net {
namespace {

Vec3 toVec(const proto::Vec3f& v) { return {v[0], v[1], v[2]}; }
proto::Vec3f toWire(Vec3 v) { return {v.x, v.y, v.z}; }

SubsampleSettings toSubsample(const proto::SessionSettings& s) {
  SubsampleSettings r;
  r.enabled = s.subsample;
  r.gridWidth = s.gridWidth;
  r.gridHeight = s.gridHeight;
  r.depth = s.gridDepth;
  r.fill = s.fill == proto::UniformFill::Exact ? UniformFill::Exact : UniformFill::Interpolate;
  r.edge = s.edge == proto::EdgeFill::Trace ? EdgeFill::Trace : EdgeFill::Fill;
  r.edgeCornerObjectsOnly = s.edgeCornerObjectsOnly;
  r.contrast = float(s.contrast);
  r.edgeContrast = float(s.edgeContrast);
  return r;
}

}  // namespace

std::optional<Camera> toCamera(const proto::WireCamera& c, std::string& error) {
  Vec3 eye = toVec(c.eye), forward = toVec(c.forward), up = toVec(c.up);
  // A unit forward keeps eye + forward away from eye at any eye magnitude
  // the renderer can use.
  forward = normalize(forward);
  if (auto e = Camera::lookAtError(eye, eye + forward, up, c.fovY)) {
    error = *e;
    return std::nullopt;
  }
  return Camera::lookAt(eye, eye + forward, up, c.fovY);
}

proto::WireCamera toWireCamera(const CameraSpec& spec) {
  return {toWire(spec.eye), toWire(spec.target - spec.eye), toWire(spec.up), spec.fovY};
}

RenderSettings toRenderSettings(const proto::SessionSettings& s, const Scene& scene) {
  RenderSettings r;
  r.width = s.width;
  r.height = s.height;
  r.maxDepth = s.maxDepth.value_or(scene.maxDepth);
  r.samplesPerAxis = s.samplesPerAxis;
  r.shadows = s.shadows;
  r.textures = s.textures;
  r.scale = s.scale;
  r.tracer = s.tracer == proto::TracerKind::Reference ? TracerKind::Reference : TracerKind::Fast;
  r.accel = s.accel == proto::AccelKind::KdTree ? AccelKind::KdTree : AccelKind::Bvh;
  r.packetWidth = s.packetWidth;
  r.shadowCache = s.shadowCache;
  r.shadowVolumes = s.shadowVolumes;
  r.lightBuffers = s.lightBuffers;
  r.precompute = s.precompute;
  r.eyeAtOrigin = s.eyeAtOrigin;
  r.screenBounds = s.screenBounds;
  r.subsample = toSubsample(s);
  // Grid mode streams the adaptive grid: its drafts are always subsampled,
  // and the client fills their cells.
  if (s.streamMode == proto::StreamMode::Grid) r.subsample.enabled = r.subsample.gridOnly = true;
  return r;
}

}  // namespace paprsek::net
