#pragma once
// Embree 3 (Debian's libembree-dev), the reference CPU ray-tracing kernels,
// on the same mesh and rays as our tracer. Compiled only when CMake found
// Embree (PAPRSEK_HAVE_EMBREE); nothing outside the benchmark links it.

#include <embree3/rtcore.h>

#include <string>

#include "render/geometry/mesh.h"
#include "report.h"
#include "tracer_mode.h"

namespace paprsek::bench {

/// One device and one committed triangle-mesh scene.
class EmbreeScene {
 public:
  /// quality: "low", "medium" (Embree's default) or "high" (spatial splits).
  /// Throws std::runtime_error with Embree's error on failure.
  EmbreeScene(const MeshData& mesh, const std::string& quality);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene scene() const { return scene_; }
  double commitMs() const { return commitMs_; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  double commitMs_ = 0;
};

/// rtcIntersect1 / rtcOccluded1.
std::unique_ptr<TracerMode> makeEmbreeSingle(const EmbreeScene& scene);
/// rtcIntersect16 / rtcOccluded16 with valid masks, coherent context.
std::unique_ptr<TracerMode> makeEmbreePacket16(const EmbreeScene& scene);

/// Version and what the library was built with (ISA support, packets).
Json embreeInfo();

}  // namespace paprsek::bench
