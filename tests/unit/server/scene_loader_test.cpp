// Scene loading: a scene with every feature loads with the right values,
// defaults apply, assets are found relative to the file and read once, and
// no mutated input escapes as anything but a SceneError.

#include "render/scene/scene_loader.h"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <sstream>

#include "render/geometry/mesh.h"
#include "render/texture/texture.h"

namespace paprsek {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(PAPRSEK_SOURCE_DIR) / "tests/data/scenes";

const Scene& allFeatures() {
  static const Scene scene = loadScene(kData / "all_features.json");
  return scene;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void expectNear(Vec3 a, Vec3 b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

std::optional<Hit> cast(const SceneObject& o, Vec3 origin, Vec3 dir) {
  TraceCounters counters;
  return o.shape->intersect({origin, dir}, 1e-4f, 1e30f, counters);
}

template <typename T>
const T& textureOf(const Scene& s, size_t material) {
  const T* t = dynamic_cast<const T*>(s.materials.at(material).texture.get());
  EXPECT_NE(t, nullptr) << "material " << material;
  return *t;
}

TEST(SceneLoader, ReadsTopLevelFields) {
  const Scene& s = allFeatures();
  EXPECT_EQ(s.name, "All features");
  EXPECT_EQ(s.sourcePath, (kData / "all_features.json").string());
  EXPECT_EQ(s.camera.eye, (Vec3{0, 2, 10}));
  EXPECT_EQ(s.camera.target, (Vec3{0, 1, 0}));
  EXPECT_EQ(s.camera.up, (Vec3{0, 1, 0}));  // normalised
  EXPECT_EQ(s.camera.fovY, 45);
  EXPECT_EQ(s.background, (Color{0.1f, 0.2f, 0.3f}));
  EXPECT_EQ(s.ambient, (Color{0.05f, 0.05f, 0.05f}));
  EXPECT_EQ(s.maxDepth, 7);
  EXPECT_TRUE(s.animated());
}

TEST(SceneLoader, AppliesDefaults) {
  Scene s = parseScene(R"({"objects": [], "materials": {"m": {}}})", "dir/minimal.json", "dir");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.sourcePath, "dir/minimal.json");
  EXPECT_EQ(s.camera.eye, (Vec3{0, 0, 5}));
  EXPECT_EQ(s.camera.up, (Vec3{0, 1, 0}));
  EXPECT_EQ(s.camera.fovY, 60);
  EXPECT_EQ(s.background, (Color{0, 0, 0}));
  EXPECT_EQ(s.ambient, (Color{0.1f, 0.1f, 0.1f}));
  EXPECT_EQ(s.maxDepth, 5);
  EXPECT_FALSE(s.animated());
  ASSERT_EQ(s.materials.size(), 1u);
  const Material& m = s.materials[0];
  EXPECT_EQ(m.name, "m");
  EXPECT_EQ(m.color, (Color{0.8f, 0.8f, 0.8f}));
  EXPECT_EQ(m.texture, nullptr);
  EXPECT_EQ(m.textureScale, (Vec2{1, 1}));
  EXPECT_EQ(m.textureOffset, (Vec2{0, 0}));
  EXPECT_EQ(m.ambient, 1);
  EXPECT_EQ(m.diffuse, 0.9f);
  EXPECT_EQ(m.specular, 0);
  EXPECT_EQ(m.specularColor, (Color{1, 1, 1}));
  EXPECT_EQ(m.shininess, 32);
  EXPECT_EQ(m.reflectivity, 0);
  EXPECT_EQ(m.transparency, 0);
  EXPECT_EQ(m.ior, 1.5f);
}

TEST(SceneLoader, MaterialsKeepFileOrderAndValues) {
  const Scene& s = allFeatures();
  std::vector<std::string> names;
  for (const Material& m : s.materials) names.push_back(m.name);
  EXPECT_EQ(names, (std::vector<std::string>{"plain", "red", "glass", "image", "image2", "floor",
                                             "stone", "oak"}));
  const Material& red = s.materials[1];
  EXPECT_EQ(red.color, (Color{1, 0, 0}));
  EXPECT_EQ(red.specular, 0.5f);
  EXPECT_EQ(red.specularColor, (Color{1, 0.9f, 0.8f}));
  EXPECT_EQ(red.shininess, 64);
  const Material& glass = s.materials[2];
  EXPECT_EQ(glass.reflectivity, 0.1f);
  EXPECT_EQ(glass.transparency, 0.9f);
  EXPECT_EQ(glass.ior, 1.33f);
  const Material& image = s.materials[3];
  EXPECT_EQ(image.textureScale, (Vec2{2, 3}));
  EXPECT_EQ(image.textureOffset, (Vec2{0.5f, -0.25f}));
  EXPECT_EQ(image.ambient, 0.5f);
  EXPECT_EQ(image.diffuse, 0.7f);
  EXPECT_EQ(s.materials[7].reflectivity, 1);
}

TEST(SceneLoader, ImageTexturesResolveAgainstTheFileAndShareTheImage) {
  const Scene& s = allFeatures();
  const auto& clamped = textureOf<ImageTexture>(s, 3);   // clamp, nearest
  const auto& repeated = textureOf<ImageTexture>(s, 4);  // defaults: repeat, bilinear
  EXPECT_EQ(&clamped.image(), &repeated.image());        // the same file is read once
  EXPECT_EQ(clamped.image().width, 2);
  EXPECT_EQ(clamped.wrap(), WrapMode::Clamp);
  EXPECT_EQ(repeated.wrap(), WrapMode::Repeat);
  // The bitmap: red, green on the top row; blue, white at the bottom.
  EXPECT_EQ(clamped.sample({0.25f, 0.25f}), (Color{0, 0, 1}));
  EXPECT_EQ(clamped.sample({0.25f, 0.75f}), (Color{1, 0, 0}));
  EXPECT_EQ(clamped.sample({0.4f, 0.4f}), (Color{0, 0, 1}));                  // nearest
  EXPECT_EQ(clamped.sample({1.25f, 0.25f}), (Color{1, 1, 1}));                // clamped to the edge
  EXPECT_EQ(repeated.sample({1.25f, 0.25f}), (Color{0, 0, 1}));               // wrapped round
  expectNear(repeated.sample({0.5f, 0.5f}), Color{0.5f, 0.5f, 0.5f}, 1e-3f);  // bilinear
}

TEST(SceneLoader, ProceduralTexturesGetTheirParameters) {
  const Scene& s = allFeatures();
  CheckerTexture checker({1, 1, 1}, {0, 0, 0}, 4);
  MarbleTexture marble({0.9f, 0.9f, 0.9f}, {0.2f, 0.2f, 0.3f}, 3, 2, 4, 7);
  WoodTexture wood({0.6f, 0.4f, 0.2f}, {0.4f, 0.25f, 0.1f}, 8, 1, 1);  // defaults
  for (Vec2 uv : {Vec2{0.01f, 0.02f}, Vec2{0.3f, 0.7f}, Vec2{-2.5f, 4.25f}, Vec2{0.9f, 0.1f}}) {
    EXPECT_EQ(textureOf<CheckerTexture>(s, 5).sample(uv), checker.sample(uv));
    EXPECT_EQ(textureOf<MarbleTexture>(s, 6).sample(uv), marble.sample(uv));
    EXPECT_EQ(textureOf<WoodTexture>(s, 7).sample(uv), wood.sample(uv));
  }
}

TEST(SceneLoader, ReadsLights) {
  const Scene& s = allFeatures();
  ASSERT_EQ(s.lights.size(), 2u);
  const PointLight& key = s.lights[0];
  EXPECT_EQ(key.name, "key");
  EXPECT_EQ(key.position, (Vec3{5, 10, 5}));
  EXPECT_EQ(key.color, (Color{2, 1.5f, 1}));
  EXPECT_EQ(key.intensity, 0.75f);
  EXPECT_FALSE(key.motion);
  const PointLight& fill = s.lights[1];
  EXPECT_EQ(fill.name, "");
  EXPECT_EQ(fill.color, (Color{1, 1, 1}));
  EXPECT_EQ(fill.intensity, 1);
  ASSERT_TRUE(fill.motion);
  EXPECT_EQ(fill.motion->kind, Motion::Kind::Oscillate);
  EXPECT_EQ(fill.motion->axis, (Vec3{0, 0, 1}));
  EXPECT_EQ(fill.motion->amplitude, 3);
  EXPECT_EQ(fill.motion->period, 4);
  EXPECT_EQ(fill.motion->phase, 0.25f);
}

TEST(SceneLoader, ReadsSphereWithOrbit) {
  const SceneObject& ball = allFeatures().objects.at(0);
  EXPECT_EQ(ball.name, "ball");
  const auto* sphere = dynamic_cast<const Sphere*>(ball.shape.get());
  ASSERT_NE(sphere, nullptr);
  EXPECT_EQ(sphere->center(), (Vec3{0, 1, 0}));
  EXPECT_EQ(sphere->radius(), 1);
  EXPECT_EQ(sphere->material(), 1u);
  ASSERT_TRUE(ball.motion);
  EXPECT_EQ(ball.motion->kind, Motion::Kind::Orbit);
  EXPECT_EQ(ball.motion->center, (Vec3{0, 0, 0}));
  EXPECT_EQ(ball.motion->axis, (Vec3{0, 1, 0}));
  EXPECT_EQ(ball.motion->period, 8);
  EXPECT_EQ(ball.motion->phase, 0);
}

TEST(SceneLoader, ReadsPlaneWithUAxis) {
  const SceneObject& floor = allFeatures().objects.at(1);
  const auto* plane = dynamic_cast<const Plane*>(floor.shape.get());
  ASSERT_NE(plane, nullptr);
  EXPECT_EQ(plane->point(), (Vec3{0, -1, 0}));
  EXPECT_EQ(plane->normal(), (Vec3{0, 1, 0}));
  auto hit = cast(floor, {1, 5, 0}, {0, -1, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->material, 5u);
  EXPECT_NEAR(hit->uv.x, std::sqrt(0.5f), 1e-5);  // u along normalize(1, 0, 1)
}

TEST(SceneLoader, ReadsTriangleWithUvs) {
  auto hit = cast(allFeatures().objects.at(2), {0.25f, 0.5f, 0}, {0, 0, -1});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 5, 1e-5);
  EXPECT_NEAR(hit->uv.x, 0.25f, 1e-5);
  EXPECT_NEAR(hit->uv.y, 0.5f, 1e-5);
  EXPECT_EQ(hit->material, 3u);
}

TEST(SceneLoader, TranslatesBox) {
  const SceneObject& box = allFeatures().objects.at(3);
  Aabb b = box.shape->bounds();
  expectNear(b.lo, {9, -1, -1});
  expectNear(b.hi, {11, 2, 3});
  auto hit = cast(box, {10, 0, 10}, {0, 0, -1});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 7, 1e-5);
  EXPECT_EQ(hit->material, 6u);
}

TEST(SceneLoader, AppliesTransformStepsInOrder) {
  // Scale 2, then rotate +90 degrees about z, then translate: the axis runs
  // from (0, 0, -10) to (-4, 0, -10) with radius 1.
  const SceneObject& cylinder = allFeatures().objects.at(4);
  Aabb b = cylinder.shape->bounds();
  expectNear(b.lo, {-4, -1, -11}, 1e-4f);
  expectNear(b.hi, {0, 1, -9}, 1e-4f);
  auto hit = cast(cylinder, {-2, 5, -10}, {0, -1, 0});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4, 1e-4);
  EXPECT_EQ(hit->material, 7u);
}

TEST(SceneLoader, BakesMeshTransformIntoVertices) {
  const SceneObject& object = allFeatures().objects.at(5);
  EXPECT_EQ(object.name, "tetra");
  const auto* mesh = dynamic_cast<const Mesh*>(object.shape.get());
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(mesh->material(), 4u);
  EXPECT_EQ(mesh->data().triangles.size(), 4u);
  std::vector<Vec3> expected = {{1, 1, 1}, {3, 1, 1}, {1, 4, 1}, {1, 1, 5}};
  for (Vec3 p : expected) {
    bool found = false;
    for (Vec3 q : mesh->data().positions) found = found || length(p - q) < 1e-5f;
    EXPECT_TRUE(found) << p.x << " " << p.y << " " << p.z;
  }
}

TEST(SceneLoader, CsgOperandsInheritTheNodeMaterial) {
  const SceneObject& carved = allFeatures().objects.at(6);
  EXPECT_EQ(carved.name, "carved");
  auto front = cast(carved, {0, 0, 30}, {0, 0, -1});  // the box, inheriting glass
  ASSERT_TRUE(front);
  EXPECT_NEAR(front->t, 9, 1e-4);
  EXPECT_EQ(front->material, 2u);
  auto cavity = cast(carved, {0, 0, 20}, {0, 0, -1});  // the sphere's own material
  ASSERT_TRUE(cavity);
  EXPECT_NEAR(cavity->t, 0.5, 1e-4);
  EXPECT_EQ(cavity->material, 0u);
  auto slab = cast(carved, {0, 0.95f, 20}, {0, -1, 0});  // the plane, two levels down
  ASSERT_TRUE(slab);
  EXPECT_NEAR(slab->t, 0.05, 1e-4);
  EXPECT_EQ(slab->material, 2u);
  EXPECT_FALSE(cast(carved, {0, 0.95f, 30}, {0, 0, -1}));  // through the removed slab
}

TEST(SceneLoader, AnimatedWhenOnlyALightMoves) {
  Scene s = parseScene(R"({"objects": [], "lights": [{"position": [0, 0, 0],
      "motion": {"type": "orbit", "center": [1, 0, 0], "period": 2}}]})",
                       "x.json", "");
  EXPECT_TRUE(s.animated());
  ASSERT_TRUE(s.lights[0].motion);
  EXPECT_EQ(s.lights[0].motion->axis, (Vec3{0, 1, 0}));  // default axis
}

TEST(SceneLoader, DeepCsgWithinTheLimitLoads) {
  std::string object = R"({"type": "sphere", "center": [0, 0, 0], "radius": 1})";
  for (int i = 0; i < 64; ++i)
    object = R"({"type": "csg", "op": "union", "left": )" + object +
             ", \"right\": " + R"({"type": "box", "min": [0, 0, 0], "max": [1, 1, 1]}})";
  object.insert(object.size() - 1, R"(, "material": "m")");
  Scene s = parseScene(R"({"materials": {"m": {}}, "objects": [)" + object + "]}", "x.json", "");
  EXPECT_EQ(s.objects.size(), 1u);
}

TEST(SceneLoader, ShippedScenesLoad) {
  fs::path scenes = fs::path(PAPRSEK_SOURCE_DIR) / "scenes";
  for (const auto& entry : fs::directory_iterator(scenes)) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(loadScene(entry.path())) << entry.path();
  }
}

TEST(SceneLoader, DocumentedExampleLoads) {
  fs::path source = PAPRSEK_SOURCE_DIR;
  std::string doc = readText(source / "docs/SCENES.md");
  size_t start = doc.find("```json\n", doc.find("## Example"));
  ASSERT_NE(start, std::string::npos);
  start += 8;
  std::string json = doc.substr(start, doc.find("```", start) - start);
  Scene s = parseScene(json, "example.json", source / "scenes");
  EXPECT_EQ(s.name, "example");
  EXPECT_EQ(s.objects.size(), 4u);
  EXPECT_TRUE(s.animated());
}

// Every number and every string of the full scene replaced in turn by
// values of wrong types and ranges: a Scene or a SceneError, nothing else.
TEST(SceneLoader, MutatedValuesGiveSceneErrorsOnly) {
  const std::string text = readText(kData / "all_features.json");
  const char* replacements[] = {
      "\"abc\"", "-1", "0",     "1e999", "-1e999",           "1e300", "null", "true",
      "[]",      "{}", "[1,2]", "2.5",   "[[[[[[[[1]]]]]]]]"};
  size_t mutations = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    bool number = (std::isdigit(static_cast<unsigned char>(c)) || c == '-') && i > 0 &&
                  !std::isalnum(static_cast<unsigned char>(text[i - 1])) && text[i - 1] != '.' &&
                  text[i - 1] != '-';
    if (!number && c != '"') continue;
    size_t end = i + 1;
    if (number) {
      while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) ||
                                   text[end] == '.' || text[end] == '-' || text[end] == '+'))
        ++end;
    } else {
      while (end < text.size() && text[end] != '"') ++end;
      ++end;
    }
    for (const char* r : replacements) {
      std::string mutated = text.substr(0, i) + r + text.substr(end);
      ++mutations;
      try {
        parseScene(mutated, "m.json", kData);
      } catch (const SceneError&) {
      } catch (...) {
        ADD_FAILURE() << "non-SceneError for " << mutated;
      }
    }
    if (!number) i = end - 1;
  }
  EXPECT_GT(mutations, 1000u);
}

// Every single-character deletion: syntax errors or SceneErrors.
TEST(SceneLoader, TruncatedAndDamagedTextGivesSceneErrorsOnly) {
  const std::string text = readText(kData / "all_features.json");
  for (size_t i = 0; i < text.size(); ++i) {
    for (const std::string& mutated : {text.substr(0, i), text.substr(0, i) + text.substr(i + 1)}) {
      try {
        parseScene(mutated, "m.json", kData);
      } catch (const SceneError&) {
      } catch (...) {
        ADD_FAILURE() << "non-SceneError at " << i;
      }
    }
  }
}

}  // namespace
}  // namespace paprsek
