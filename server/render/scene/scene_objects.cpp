#include "render/scene/scene_objects.h"

#include <array>
#include <cmath>
#include <string>

#include "render/geometry/csg.h"
#include "render/geometry/transformed.h"

namespace paprsek {

namespace {

enum class Kind { Sphere, Plane, Triangle, Box, Cylinder, Mesh, Csg };

const std::vector<std::string_view> kKinds = {"sphere",   "plane", "triangle", "box",
                                              "cylinder", "mesh",  "csg"};

std::string_view kindName(Kind k) { return kKinds[size_t(k)]; }

std::vector<std::string_view> keysFor(Kind kind, bool topLevel) {
  static const std::vector<std::string_view> specific[] = {
      {"center", "radius"},   {"point", "normal", "u_axis"}, {"vertices", "uvs"},
      {"min", "max"},         {"base", "top", "radius"},     {"file"},
      {"op", "left", "right"}};
  std::vector<std::string_view> keys = {"type", "name"};
  const auto& own = specific[size_t(kind)];
  keys.insert(keys.end(), own.begin(), own.end());
  keys.insert(keys.end(), {"material", "transform"});
  if (topLevel) keys.push_back("motion");
  return keys;
}

ShapePtr sphere(const JsonValue& v, uint32_t material) {
  Vec3 center = v.at("center").vec3();
  float radius = v.at("radius").positive();
  return guarded(v, [&] { return std::make_shared<Sphere>(center, radius, material); });
}

ShapePtr plane(const JsonValue& v, uint32_t material) {
  Vec3 point = v.at("point").vec3();
  Vec3 normal = v.at("normal").unitVector();
  std::optional<Vec3> uAxis;
  if (auto u = v.find("u_axis")) {
    uAxis = u->unitVector();
    if (!(length(cross(normal, *uAxis)) > 1e-6f)) u->expected("a vector not parallel to normal");
  }
  return guarded(v, [&] { return std::make_shared<Plane>(point, normal, material, uAxis); });
}

// Not collinear (sine of the corner angle above 1e-7), with a finite normal.
bool properTriangle(const std::array<Vec3, 3>& p) {
  double e1[3], e2[3];
  for (int i = 0; i < 3; ++i) e1[i] = double(p[1][i]) - p[0][i], e2[i] = double(p[2][i]) - p[0][i];
  double c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                 e1[0] * e2[1] - e1[1] * e2[0]};
  auto len = [](const double* d) { return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]); };
  return len(c) > 1e-7 * len(e1) * len(e2) && isFinite(normalize(cross(p[1] - p[0], p[2] - p[0])));
}

ShapePtr triangle(const JsonValue& v, uint32_t material) {
  JsonValue vertices = v.at("vertices");
  auto vs = vertices.items(3, "an array of 3 points");
  std::array<Vec3, 3> p = {vs[0].vec3(), vs[1].vec3(), vs[2].vec3()};
  if (!properTriangle(p)) vertices.expected("3 points not on one line");
  std::optional<std::array<Vec2, 3>> uvs;
  if (auto u = v.find("uvs")) {
    auto us = u->items(3, "an array of 3 [u, v] pairs");
    uvs = std::array<Vec2, 3>{us[0].vec2(), us[1].vec2(), us[2].vec2()};
  }
  return guarded(v, [&] { return std::make_shared<Triangle>(p, material, uvs); });
}

ShapePtr box(const JsonValue& v, uint32_t material) {
  Vec3 lo = v.at("min").vec3();
  Vec3 hi = v.at("max").vec3();
  if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z))
    v.at("max").expected("a point greater than min on every axis");
  return guarded(v, [&] { return std::make_shared<Box>(lo, hi, material); });
}

ShapePtr cylinder(const JsonValue& v, uint32_t material) {
  Vec3 base = v.at("base").vec3();
  Vec3 top = v.at("top").vec3();
  float radius = v.at("radius").positive();
  Vec3 axis = top - base;
  if (!(length(axis) > 0) || !isFinite(normalize(axis)))
    v.at("top").expected("a point different from base");
  return guarded(v, [&] { return std::make_shared<Cylinder>(base, top, radius, material); });
}

ShapePtr primitive(const JsonValue& v, Kind kind, uint32_t material) {
  switch (kind) {
    case Kind::Sphere:
      return sphere(v, material);
    case Kind::Plane:
      return plane(v, material);
    case Kind::Triangle:
      return triangle(v, material);
    case Kind::Box:
      return box(v, material);
    default:
      return cylinder(v, material);
  }
}

bool finitePositions(const MeshData& data) {
  for (Vec3 p : data.positions)
    if (!isFinite(p)) return false;
  return true;
}

}  // namespace

SceneObject ObjectReader::read(const JsonValue& v) {
  SceneObject object;
  object.shape = shape(v, std::nullopt, 0);
  object.name = fieldOr(v, "name", std::string(), &JsonValue::string);
  if (auto m = v.find("motion")) object.motion = readMotion(*m);
  return object;
}

ShapePtr ObjectReader::shape(const JsonValue& v, std::optional<uint32_t> material, int csgDepth) {
  Kind kind = Kind(v.at("type").choice(kKinds));
  bool operand = csgDepth > 0;
  if (operand && (kind == Kind::Triangle || kind == Kind::Mesh)) {
    v.fail("a csg operand must be a closed solid (sphere, plane, box, cylinder or csg), got " +
           std::string(kindName(kind)));
  }
  if (auto m = v.find("motion"); m && operand)
    m->fail("motion is allowed on top-level objects only");
  v.checkKeys(keysFor(kind, !operand));
  if (auto name = v.find("name"); name && operand) name->string();  // checked, not kept
  if (auto m = v.find("material")) material = uint32_t(materials_.lookup(*m));
  if (!material && kind != Kind::Csg) v.fail("missing field \"material\"");
  Transform transform = fieldOr(v, "transform", Transform{}, readTransform);
  if (kind == Kind::Mesh) return mesh(v, *material, transform);
  ShapePtr s = kind == Kind::Csg ? csg(v, material, csgDepth + 1) : primitive(v, kind, *material);
  return guarded(v, [&] { return transformShape(s, transform); });
}

ShapePtr ObjectReader::csg(const JsonValue& v, std::optional<uint32_t> material, int csgDepth) {
  if (csgDepth > kMaxCsgDepth) v.fail("csg nesting deeper than 64 levels");
  CsgOp op = CsgOp(v.at("op").choice({"union", "intersection", "difference"}));
  ShapePtr left = shape(v.at("left"), material, csgDepth);
  ShapePtr right = shape(v.at("right"), material, csgDepth);
  return guarded(v, [&] { return std::make_shared<Csg>(op, left, right); });
}

ShapePtr ObjectReader::mesh(const JsonValue& v, uint32_t material, const Transform& transform) {
  JsonValue file = v.at("file");
  MeshData data = meshData(file);
  if (!transform.isIdentity()) {
    guarded(v, [&] { transformMesh(data, transform); });
    if (!finitePositions(data))
      v.at("transform").expected("a transform that keeps the mesh finite");
  }
  return guarded(v, [&] { return std::make_shared<Mesh>(std::move(data), material); });
}

const MeshData& ObjectReader::meshData(const JsonValue& file) {
  std::filesystem::path path = (baseDir_ / file.string()).lexically_normal();
  if (auto it = meshes_.find(path); it != meshes_.end()) return it->second;
  MeshData data = guarded(file, [&] { return loadObj(path); });
  if (data.triangles.empty()) file.fail(path.string() + ": the mesh has no triangles");
  if (!finitePositions(data)) file.fail(path.string() + ": a vertex position is not finite");
  return meshes_.emplace(path, std::move(data)).first->second;
}

}  // namespace paprsek
