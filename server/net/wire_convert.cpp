#include "net/wire_convert.h"

namespace paprsek::net {
namespace {

Vec3 toVec(const proto::Vec3f& v) { return {v[0], v[1], v[2]}; }
proto::Vec3f toWire(Vec3 v) { return {v.x, v.y, v.z}; }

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
  return r;
}

}  // namespace paprsek::net
