#include "embree_tracer.h"

#include <cstring>
#include <limits>
#include <stdexcept>

#include "timing.h"

namespace paprsek::bench {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

void check(RTCDevice device, const char* what) {
  RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("embree: ") + what + " failed, error " +
                             std::to_string(int(e)));
}

RTCBuildQuality buildQuality(const std::string& name) {
  if (name == "low") return RTC_BUILD_QUALITY_LOW;
  if (name == "medium") return RTC_BUILD_QUALITY_MEDIUM;
  if (name == "high") return RTC_BUILD_QUALITY_HIGH;
  throw std::invalid_argument("--embree-quality: expected low, medium or high, got '" + name + "'");
}

RTCGeometry triangleGeometry(RTCDevice device, const MeshData& mesh) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree over-allocates new vertex buffers for its 16-byte loads.
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
  auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
  check(device, "rtcSetNewGeometryBuffer");
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    v[3 * i] = mesh.positions[i].x, v[3 * i + 1] = mesh.positions[i].y;
    v[3 * i + 2] = mesh.positions[i].z;
  }
  static_assert(sizeof(mesh.triangles[0]) == 3 * sizeof(unsigned));
  std::memcpy(t, mesh.triangles.data(), mesh.triangles.size() * 3 * sizeof(unsigned));
  rtcCommitGeometry(g);
  return g;
}

RTCRay toEmbree(const Ray& r, float tMin, float tMax) {
  RTCRay e{};
  e.org_x = r.origin.x, e.org_y = r.origin.y, e.org_z = r.origin.z;
  e.dir_x = r.dir.x, e.dir_y = r.dir.y, e.dir_z = r.dir.z;
  e.tnear = tMin, e.tfar = tMax;
  e.mask = ~0u;
  return e;
}

class EmbreeSingle final : public TracerMode {
 public:
  explicit EmbreeSingle(RTCScene scene) : scene_(scene) {}
  std::string name() const override { return "embree x1"; }
  int lanes() const override { return 1; }

  void intersect(const RayStream& s, size_t first, size_t last, float* hitT) const override {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (size_t i = first * size_t(s.lanes); i < last * size_t(s.lanes); ++i) {
      if (s.pixel[i] < 0) continue;
      RTCRayHit rh{};
      rh.ray = toEmbree(s.rays[i], s.tMin[i], s.tMax[i]);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene_, &context, &rh);
      hitT[s.pixel[i]] = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID ? rh.ray.tfar : kInf;
    }
  }
  void occluded(const RayStream& s, size_t first, size_t last, uint8_t* out) const override {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (size_t i = first * size_t(s.lanes); i < last * size_t(s.lanes); ++i) {
      if (s.pixel[i] < 0) continue;
      RTCRay ray = toEmbree(s.rays[i], s.tMin[i], s.tMax[i]);
      rtcOccluded1(scene_, &context, &ray);
      out[s.pixel[i]] = ray.tfar < 0;  // Embree sets tfar to -inf on a hit
    }
  }

 private:
  RTCScene scene_;
};

class EmbreePacket16 final : public TracerMode {
 public:
  explicit EmbreePacket16(RTCScene scene) : scene_(scene) {}
  std::string name() const override { return "embree x16"; }
  int lanes() const override { return 16; }

  void intersect(const RayStream& s, size_t first, size_t last, float* hitT) const override {
    RTCIntersectContext context = coherentContext();
    for (size_t p = first; p < last; ++p) {
      alignas(64) int valid[16];
      size_t base = p * 16;
      if (!validLanes(s, base, valid)) continue;
      RTCRayHit16 rh;
      load(s, base, rh.ray);
      for (int l = 0; l < 16; ++l) rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
      for (int l = 0; l < 16; ++l) rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect16(valid, scene_, &context, &rh);
      for (int l = 0; l < 16; ++l)
        if (valid[l])
          hitT[s.pixel[base + l]] =
              rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID ? rh.ray.tfar[l] : kInf;
    }
  }
  void occluded(const RayStream& s, size_t first, size_t last, uint8_t* out) const override {
    RTCIntersectContext context = coherentContext();
    for (size_t p = first; p < last; ++p) {
      alignas(64) int valid[16];
      size_t base = p * 16;
      if (!validLanes(s, base, valid)) continue;
      RTCRay16 ray;
      load(s, base, ray);
      rtcOccluded16(valid, scene_, &context, &ray);
      for (int l = 0; l < 16; ++l)
        if (valid[l]) out[s.pixel[base + l]] = ray.tfar[l] < 0;
    }
  }

 private:
  static RTCIntersectContext coherentContext() {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // primary and shadow blocks are coherent
    return context;
  }
  /// Embree's valid mask (-1 active, 0 not); false when no lane is active.
  static bool validLanes(const RayStream& s, size_t base, int* valid) {
    bool any = false;
    for (int l = 0; l < 16; ++l) {
      valid[l] = s.pixel[base + l] >= 0 ? -1 : 0;
      any |= valid[l] != 0;
    }
    return any;
  }
  static void load(const RayStream& s, size_t base, RTCRay16& r) {
    for (int l = 0; l < 16; ++l) {
      const Ray& ray = s.rays[base + l];
      r.org_x[l] = ray.origin.x, r.org_y[l] = ray.origin.y, r.org_z[l] = ray.origin.z;
      r.dir_x[l] = ray.dir.x, r.dir_y[l] = ray.dir.y, r.dir_z[l] = ray.dir.z;
      r.tnear[l] = s.tMin[base + l], r.tfar[l] = s.tMax[base + l];
      r.time[l] = 0, r.mask[l] = ~0u, r.id[l] = 0, r.flags[l] = 0;
    }
  }

  RTCScene scene_;
};

}  // namespace

EmbreeScene::EmbreeScene(const MeshData& mesh, const std::string& quality) {
  RTCBuildQuality q = buildQuality(quality);
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error("embree: rtcNewDevice failed");
  scene_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(scene_, q);
  RTCGeometry g = triangleGeometry(device_, mesh);
  rtcAttachGeometry(scene_, g);
  rtcReleaseGeometry(g);
  auto start = Clock::now();
  rtcCommitScene(scene_);
  commitMs_ = msSince(start);
  check(device_, "rtcCommitScene");
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

std::unique_ptr<TracerMode> makeEmbreeSingle(const EmbreeScene& scene) {
  return std::make_unique<EmbreeSingle>(scene.scene());
}

std::unique_ptr<TracerMode> makeEmbreePacket16(const EmbreeScene& scene) {
  return std::make_unique<EmbreePacket16>(scene.scene());
}

Json embreeInfo() {
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) return {{"version", RTC_VERSION_STRING}};
  auto property = [&](RTCDeviceProperty p) { return rtcGetDeviceProperty(device, p); };
  Json info = {
      {"version", RTC_VERSION_STRING},
      // Native 16-wide packets: Embree chose its AVX-512 kernels on this CPU.
      {"native_ray16", property(RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) != 0},
      {"native_ray8", property(RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0},
      {"tasking_system", property(RTC_DEVICE_PROPERTY_TASKING_SYSTEM)},  // 0 internal, 1 TBB, 2 PPL
      {"backface_culling", property(RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED) != 0}};
  rtcReleaseDevice(device);
  return info;
}

}  // namespace paprsek::bench
