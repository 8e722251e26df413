#pragma once
// Scenes the benchmark makes in code or adapts from the shipped ones: a
// single mesh, scene 2's room with N lights, and N spheres filling a box.

#include <filesystem>
#include <memory>
#include <string>

#include "render/core/camera.h"
#include "render/geometry/mesh.h"
#include "render/scene/scene.h"

namespace paprsek::bench {

/// scenes/<name>.json under `dir`.
std::shared_ptr<const Scene> loadNamedScene(const std::filesystem::path& dir,
                                            const std::string& name);
/// The camera the scene file asks for.
Camera sceneCamera(const Scene& scene);

/// One mesh object (one plain material) and one white light.
std::shared_ptr<const Scene> meshScene(std::shared_ptr<const Mesh> mesh, Vec3 light,
                                       const std::string& name);

/// `room` (scene 2) with its lights replaced by `count` still lights on a
/// ring under the ceiling, sharing the original total intensity.
std::shared_ptr<const Scene> withLightRing(const Scene& room, int count);

/// The object-count scene: `count` spheres on a jittered lattice filling a
/// fixed box, radius shrinking as count^(-1/3) so the picture's coverage
/// stays about the same; a floor and one light; deterministic.
std::shared_ptr<const Scene> sphereLattice(size_t count);
/// The fixed camera that sees the whole lattice box.
Camera latticeCamera();

}  // namespace paprsek::bench
