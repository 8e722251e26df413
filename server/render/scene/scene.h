#pragma once
// A loaded scene: what a scene file describes, immutable once loaded and
// shared by every frame and every client that renders it.

#include <optional>
#include <string>
#include <vector>

#include "render/geometry/primitives.h"
#include "render/scene/material.h"
#include "render/scene/motion.h"

namespace paprsek {

struct PointLight {
  std::string name;
  Vec3 position;
  Color color{1, 1, 1};
  float intensity = 1;
  std::optional<Motion> motion;

  Color radiance() const { return color * intensity; }
  Vec3 positionAt(double time) const {
    return motion ? position + motion->offset(position, time) : position;
  }
};

struct SceneObject {
  std::string name;
  ShapePtr shape;  // in world space at rest
  std::optional<Motion> motion;
};

struct CameraSpec {
  Vec3 eye{0, 0, 5};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  float fovY = 60;  // degrees, vertical
};

struct Scene {
  std::string name;       // from the file, or its stem
  std::string sourcePath; // for messages
  CameraSpec camera;
  Color background{0, 0, 0};
  Color ambient{0.1f, 0.1f, 0.1f};  // global ambient light
  int maxDepth = 5;                 // recursion depth the scene is made for
  std::vector<Material> materials;
  std::vector<PointLight> lights;
  std::vector<SceneObject> objects;

  bool animated() const;
};

}  // namespace paprsek
