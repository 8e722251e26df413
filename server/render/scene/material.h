#pragma once

#include <memory>
#include <string>

#include "render/texture/texture.h"

namespace paprsek {

/// Surface properties (thesis 2.3.1). The surface colour is `color`, or the
/// texture's sample when there is one (and textures are on).
///   local = ambient * sceneAmbient * surface
///         + sum over unshadowed lights L of
///             radiance_L * (diffuse * surface * max(n.L, 0)
///                         + specular * specularColor * max(R_L.V, 0)^shininess)
///   colour = (1 - reflectivity - transparency) * local
///          + reflectivity * reflected + transparency * refracted
/// Total internal reflection sends the transparent share to the reflection.
struct Material {
  std::string name;
  Color color{0.8f, 0.8f, 0.8f};
  std::shared_ptr<const Texture> texture;  // null: plain colour
  Vec2 textureScale{1, 1};                 // uv' = uv * scale + offset
  Vec2 textureOffset{0, 0};
  float ambient = 1.0f;
  float diffuse = 0.9f;
  float specular = 0.0f;
  Color specularColor{1, 1, 1};
  float shininess = 32.0f;
  float reflectivity = 0.0f;
  float transparency = 0.0f;
  float ior = 1.5f;  // index of refraction inside the surface (outside: 1)

  Color surfaceColor(Vec2 uv, bool texturesOn) const {
    if (!texture || !texturesOn) return color;
    return texture->sample({uv.x * textureScale.x + textureOffset.x,
                            uv.y * textureScale.y + textureOffset.y});
  }
};

}  // namespace paprsek
