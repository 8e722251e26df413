// Triangle meshes: OBJ loading and its errors, the mesh's own hierarchy
// against brute force, surface details and transforms.

#include "render/geometry/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "geometry_expect.h"

namespace paprsek {
namespace {

using namespace testing_support;

const std::filesystem::path kMeshes =
    std::filesystem::path(PAPRSEK_SOURCE_DIR) / "tests/data/meshes";

std::optional<Hit> hit(const Shape& s, const Ray& r, float tMin = 0, float tMax = kInf) {
  TraceCounters c;
  return s.intersect(r, tMin, tMax, c);
}

bool occluded(const Shape& s, const Ray& r, float tMin = 0, float tMax = kInf) {
  TraceCounters c;
  return s.occluded(r, tMin, tMax, c);
}

/// A height field over [0, n]^2 in x, y: 2 n^2 triangles.
MeshData terrain(int n) {
  MeshData d;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x)
      d.positions.push_back({float(x), float(y), 0.5f * std::sin(x * 0.7f) * std::cos(y * 0.45f)});
  auto at = [n](int x, int y) { return static_cast<uint32_t>(y * (n + 1) + x); };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      d.triangles.push_back({at(x, y), at(x + 1, y), at(x + 1, y + 1)});
      d.triangles.push_back({at(x, y), at(x + 1, y + 1), at(x, y + 1)});
    }
  return d;
}

// ---------------------------------------------------------------- Loading

TEST(LoadObj, CubeWithNormalsAndUvs) {
  MeshData d = loadObj(kMeshes / "cube.obj");
  EXPECT_EQ(d.triangles.size(), 12u);  // six quads, triangulated
  EXPECT_EQ(d.positions.size(), 24u);  // 8 corners x 3 faces' normals each
  EXPECT_EQ(d.normals.size(), 24u);
  EXPECT_EQ(d.uvs.size(), 24u);
}

TEST(LoadObj, TetrahedronWithPositionsOnly) {
  MeshData d = loadObj(kMeshes / "tetrahedron.obj");
  EXPECT_EQ(d.triangles.size(), 4u);
  EXPECT_EQ(d.positions.size(), 4u);  // shared corners are one vertex
  EXPECT_TRUE(d.normals.empty());
  EXPECT_TRUE(d.uvs.empty());
}

class ObjFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() /
           ("paprsek_mesh_test_" + std::to_string(rd()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path write(const std::string& text, const std::string& name = "m.obj") {
    std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  /// The message loadObj throws for `path` (empty if it does not throw).
  static std::string errorOf(const std::filesystem::path& path) {
    try {
      loadObj(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
};

constexpr const char* kFourVertices = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

TEST_F(ObjFile, MissingFile) {
  const auto p = dir_ / "absent.obj";
  EXPECT_EQ(errorOf(p), p.string() + ": cannot open file");
  EXPECT_EQ(errorOf(dir_), dir_.string() + ": cannot open file");  // a directory
}

TEST_F(ObjFile, VertexIndexOutOfRange) {
  const auto p = write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  EXPECT_EQ(errorOf(p), p.string() + ": face 1 refers to vertex 9 of 3");
}

TEST_F(ObjFile, BadQuadIsReportedWithTheFilesFaceNumber) {
  // tinyobjloader's triangulation would silently drop this quad.
  const auto p = write(std::string(kFourVertices) + "f 1 2 3 4\nf 1 2 3\nf 1 2 3 7\n");
  EXPECT_EQ(errorOf(p), p.string() + ": face 3 refers to vertex 7 of 4");
  const auto pentagon = write(std::string(kFourVertices) + "f 1 2 3 4 12\n", "p.obj");
  EXPECT_EQ(errorOf(pentagon), pentagon.string() + ": face 1 refers to vertex 12 of 4");
}

TEST_F(ObjFile, NormalAndTexcoordIndicesOutOfRange) {
  const auto n = write(std::string(kFourVertices) + "vn 0 0 1\nf 1//1 2//1 3//5\n");
  EXPECT_EQ(errorOf(n), n.string() + ": face 1 refers to normal 5 of 1");
  const auto t =
      write(std::string(kFourVertices) + "vt 0 0\nvt 1 0\nf 1/1 2/2 3/2\nf 1/1 3/3 4/1\n", "t.obj");
  EXPECT_EQ(errorOf(t), t.string() + ": face 2 refers to texcoord 3 of 2");
  const auto rel = write(std::string(kFourVertices) + "f -1 -2 -9\n", "r.obj");
  EXPECT_EQ(errorOf(rel),
            rel.string() + ": face 1 has a relative vertex index before the first vertex");
}

TEST_F(ObjFile, NoTriangles) {
  const auto p = write(kFourVertices);
  EXPECT_EQ(errorOf(p), p.string() + ": no triangles");
  const auto empty = write("", "e.obj");
  EXPECT_EQ(errorOf(empty), empty.string() + ": no triangles");
  const auto lines = write(std::string(kFourVertices) + "l 1 2 3\n", "l.obj");
  EXPECT_EQ(errorOf(lines), lines.string() + ": no triangles");
}

TEST_F(ObjFile, ParseErrorsAndNonFiniteValuesNameThePath) {
  const auto zero = write(std::string(kFourVertices) + "f 0 1 2\n");
  const std::string msg = errorOf(zero);
  EXPECT_EQ(msg.rfind(zero.string() + ": ", 0), 0u) << msg;
  EXPECT_GT(msg.size(), zero.string().size() + 2);
  const auto huge = write("v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "h.obj");
  EXPECT_EQ(errorOf(huge), huge.string() + ": vertex 1 is not finite");
}

TEST_F(ObjFile, SharedCornersAreMergedAndMixedNormalsDropped) {
  MeshData quad = loadObj(write(std::string(kFourVertices) + "f 1 2 3 4\n"));
  EXPECT_EQ(quad.positions.size(), 4u);
  EXPECT_EQ(quad.triangles.size(), 2u);
  // Some corners without a normal: normals are all or nothing.
  MeshData mixed =
      loadObj(write(std::string(kFourVertices) + "vn 0 0 1\nf 1//1 2//1 3//1\nf 1 3 4\n", "x.obj"));
  EXPECT_TRUE(mixed.normals.empty());
  EXPECT_EQ(mixed.positions.size(), 4u);
  // The same position with two normals becomes two vertices.
  MeshData split = loadObj(write(
      std::string(kFourVertices) + "vn 0 0 1\nvn 0 0 -1\nf 1//1 2//1 3//1\nf 1//2 3//2 4//2\n",
      "s.obj"));
  EXPECT_EQ(split.positions.size(), 6u);
  EXPECT_EQ(split.normals.size(), 6u);
}

TEST_F(ObjFile, MaterialsAreIgnored) {
  MeshData d = loadObj(write(std::string("mtllib missing.mtl\nusemtl red\n") + kFourVertices +
                             "f 1 2 3\nusemtl blue\nf 1 3 4\n"));
  EXPECT_EQ(d.triangles.size(), 2u);
}

// ------------------------------------------------------------ Intersection

TEST(Mesh, CubeHitHasKnownTNormalAndUv) {
  Mesh m(loadObj(kMeshes / "cube.obj"), 6);
  Ray r{{0.5f, -0.5f, -5}, {0, 0, 1}};
  auto h = hit(m, r);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 4);  // the near face, not the far one at t = 6
  EXPECT_VEC3_NEAR(h->normal, (Vec3{0, 0, -1}), kEps);
  // The -z face maps (x, y) = (1, -1) .. (-1, 1) to uv (0, 0) .. (1, 1).
  EXPECT_NEAR(h->uv.x, 0.25f, kEps);
  EXPECT_NEAR(h->uv.y, 0.25f, kEps);
  EXPECT_EQ(h->material, 6u);
  EXPECT_EQ(h->object, 0u);
  EXPECT_TRUE(occluded(m, r));
  EXPECT_EQ(m.bounds().lo, (Vec3{-1, -1, -1}));
  EXPECT_EQ(m.bounds().hi, (Vec3{1, 1, 1}));
}

TEST(Mesh, CubeFromInsideBehindAndRange) {
  Mesh m(loadObj(kMeshes / "cube.obj"), 0);
  auto inside = hit(m, {{0.1f, 0.2f, 0}, {0, 0, 1}});
  ASSERT_TRUE(inside);
  EXPECT_FLOAT_EQ(inside->t, 1);
  EXPECT_VEC3_NEAR(inside->normal, (Vec3{0, 0, 1}), kEps);  // the face's own orientation
  Ray r{{0.5f, -0.5f, -5}, {0, 0, 1}};
  EXPECT_FALSE(hit(m, {{0, 0, 5}, {0, 0, 1}}));  // entirely behind
  EXPECT_FALSE(hit(m, r, 0, 4));
  EXPECT_FALSE(occluded(m, r, 0, 4));
  EXPECT_FLOAT_EQ(hit(m, r, 4, kInf)->t, 6);
  EXPECT_FALSE(hit(m, r, 6, kInf));
  Ray scaled{{0.5f, -0.5f, -5}, {0, 0, 8}};
  auto s = hit(m, scaled);
  ASSERT_TRUE(s);
  EXPECT_FLOAT_EQ(s->t, 0.5f);
  EXPECT_VEC3_NEAR(scaled.at(s->t), (Vec3{0.5f, -0.5f, -1}), kEps);
}

TEST(Mesh, TetrahedronGeometricNormalAndBarycentricUv) {
  Mesh m(loadObj(kMeshes / "tetrahedron.obj"), 0);
  auto h = hit(m, {{1, 1, 1}, {-1, -1, -1}});  // onto the face x + y + z = 1
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 2.0f / 3, kEps);
  EXPECT_VEC3_NEAR(h->normal, normalize(Vec3{1, 1, 1}), kEps);
  EXPECT_NEAR(h->uv.x, 1.0f / 3, kEps);
  EXPECT_NEAR(h->uv.y, 1.0f / 3, kEps);
  // Double-sided: hit from inside, with the same normal.
  auto back = hit(m, {{0.1f, 0.1f, 0.1f}, {1, 1, 1}});
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->t, 0.7f / 3, kEps);
  EXPECT_VEC3_NEAR(back->normal, normalize(Vec3{1, 1, 1}), kEps);
}

TEST(Mesh, NearestOfManyLayers) {
  // Twelve stacked unit squares at z = 0 .. 11, shuffled, so the hierarchy
  // has interior nodes.
  MeshData d;
  const int order[] = {7, 2, 11, 0, 5, 9, 3, 10, 1, 6, 8, 4};
  for (int z : order) {
    const auto base = static_cast<uint32_t>(d.positions.size());
    for (Vec3 p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}})
      d.positions.push_back(p + Vec3{0, 0, float(z)});
    d.triangles.push_back({base, base + 1, base + 2});
    d.triangles.push_back({base, base + 2, base + 3});
  }
  Mesh m(std::move(d), 0);
  EXPECT_FLOAT_EQ(hit(m, {{0.3f, 0.6f, -1}, {0, 0, 1}})->t, 1);
  EXPECT_FLOAT_EQ(hit(m, {{0.3f, 0.6f, 20}, {0, 0, -1}})->t, 9);
  EXPECT_FLOAT_EQ(hit(m, {{0.3f, 0.6f, 4.5f}, {0, 0, 1}})->t, 0.5f);
  EXPECT_FLOAT_EQ(hit(m, {{0.3f, 0.6f, 4.5f}, {0, 0, -1}})->t, 0.5f);
  EXPECT_FLOAT_EQ(hit(m, {{0.3f, 0.6f, -1}, {0, 0, 1}}, 3.5f, kInf)->t, 4);
}

TEST(Mesh, HierarchyAgreesWithBruteForce) {
  const MeshData d = terrain(40);
  Mesh m(d, 0);
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> xy(-5, 45), z(-3, 3), dir(-1, 1);
  int hits = 0;
  for (int i = 0; i < 1500; ++i) {
    Ray r{{xy(rng), xy(rng), z(rng)}, {dir(rng), dir(rng), dir(rng)}};
    const float tMax = i % 3 == 0 ? 10.0f : kInf;
    std::optional<Hit> best;
    for (const auto& tri : d.triangles) {
      Triangle t({d.positions[tri[0]], d.positions[tri[1]], d.positions[tri[2]]}, 0);
      if (auto h = hit(t, r, 0, best ? best->t : tMax)) best = h;
    }
    auto h = hit(m, r, 0, tMax);
    ASSERT_EQ(h.has_value(), best.has_value()) << i;
    EXPECT_EQ(occluded(m, r, 0, tMax), best.has_value()) << i;
    if (!h) continue;
    ++hits;
    EXPECT_EQ(h->t, best->t) << i;
    EXPECT_VEC3_NEAR(h->normal, best->normal, 1e-6f);
  }
  EXPECT_GT(hits, 300);
}

TEST(Mesh, CountsEveryTriangleTestAndCullsWithItsHierarchy) {
  Mesh m(terrain(40), 0);  // 3200 triangles
  TraceCounters miss;
  m.intersect({{-5, -5, 5}, {-1, 0, 0}}, 0, kInf, miss);
  EXPECT_EQ(miss.intersectionTests, 0u);  // outside the root box
  TraceCounters down;
  ASSERT_TRUE(m.intersect({{20.3f, 17.6f, 5}, {0, 0, -1}}, 0, kInf, down));
  EXPECT_GE(down.intersectionTests, 1u);
  EXPECT_LT(down.intersectionTests, 64u);
  TraceCounters shadow;
  EXPECT_TRUE(m.occluded({{20.3f, 17.6f, 5}, {0, 0, -1}}, 0, kInf, shadow));
  EXPECT_LE(shadow.intersectionTests, down.intersectionTests);
}

TEST(Mesh, InterpolatesVertexNormalsAndUvs) {
  MeshData d;
  d.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  d.normals = {{0, 0, 1}, normalize(Vec3{1, 0, 1}), normalize(Vec3{0, 1, 1})};
  d.uvs = {{0, 0}, {2, 0}, {0, 4}};
  d.triangles = {{0, 1, 2}};
  Mesh m(d, 0);
  auto h = hit(m, {{0.25f, 0.5f, 1}, {0, 0, -1}});
  ASSERT_TRUE(h);
  const Vec3 expected =
      normalize(d.normals[0] * 0.25f + d.normals[1] * 0.25f + d.normals[2] * 0.5f);
  EXPECT_VEC3_NEAR(h->normal, expected, kEps);
  EXPECT_NEAR(h->uv.x, 0.5f, kEps);
  EXPECT_NEAR(h->uv.y, 2.0f, kEps);
  // Vertex normals that cancel out fall back to the geometric normal.
  d.normals = {{0, 0, 1}, {0, 0, -1}, {0, 0, -1}};
  Mesh opposed(d, 0);
  auto g = hit(opposed, {{0.25f, 0.25f, 1}, {0, 0, -1}});  // 0.5 n0 + 0.25 n1 + 0.25 n2 = 0
  ASSERT_TRUE(g);
  EXPECT_VEC3_NEAR(g->normal, (Vec3{0, 0, 1}), kEps);
}

TEST(Mesh, RejectsInvalidData) {
  EXPECT_THROW(Mesh(MeshData{}, 0), std::invalid_argument);
  MeshData d;
  d.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  d.triangles = {{0, 1, 3}};
  EXPECT_THROW(Mesh(d, 0), std::invalid_argument);
  d.triangles = {{0, 1, 2}};
  EXPECT_NO_THROW(Mesh(d, 0));
  MeshData normals = d;
  normals.normals = {{0, 0, 1}};
  EXPECT_THROW(Mesh(normals, 0), std::invalid_argument);
  MeshData uvs = d;
  uvs.uvs = {{0, 0}, {1, 1}};
  EXPECT_THROW(Mesh(uvs, 0), std::invalid_argument);
  MeshData nan = d;
  nan.positions[1].y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(Mesh(nan, 0), std::invalid_argument);
  MeshData noTriangles = d;
  noTriangles.triangles.clear();
  EXPECT_THROW(Mesh(noTriangles, 0), std::invalid_argument);
}

// -------------------------------------------------------------- Transform

TEST(TransformMesh, PositionsAndNormals) {
  MeshData d = loadObj(kMeshes / "cube.obj");
  transformMesh(d, Transform::scaling({2, 1, 1}).then(Transform::translation({0, 5, 0})));
  Mesh m(d, 0);
  EXPECT_VEC3_NEAR(m.bounds().lo, (Vec3{-2, 4, -1}), kEps);
  EXPECT_VEC3_NEAR(m.bounds().hi, (Vec3{2, 6, 1}), kEps);
  auto h = hit(m, {{5, 5.3f, 0.2f}, {-1, 0, 0}});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 3);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{1, 0, 0}), kEps);
  for (const Vec3& n : d.normals) EXPECT_NEAR(length(n), 1, kEps);
}

TEST(TransformMesh, ShearedNormalsUseTheInverseTranspose) {
  MeshData d;
  d.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  d.normals = {normalize(Vec3{1, 0, 1}), normalize(Vec3{1, 0, 1}), normalize(Vec3{1, 0, 1})};
  d.triangles = {{0, 1, 2}};
  transformMesh(d, Transform::scaling({1, 1, 2}));
  // (1, 0, 1) by S^-T = diag(1, 1, 1/2): (1, 0, 0.5).
  EXPECT_VEC3_NEAR(d.normals[0], normalize(Vec3{1, 0, 0.5f}), kEps);
}

TEST(TransformMesh, MirroringKeepsTheWindingOutward) {
  MeshData d = loadObj(kMeshes / "tetrahedron.obj");
  transformMesh(d, Transform::scaling({-1, 1, 1}));
  Mesh m(d, 0);
  // The slanted face is now -x + y + z = 1; its geometric normal must still
  // point out of the solid.
  auto h = hit(m, {{-1, 1, 1}, {1, -1, -1}});
  ASSERT_TRUE(h);
  EXPECT_VEC3_NEAR(h->normal, normalize(Vec3{-1, 1, 1}), kEps);
  EXPECT_THROW(transformMesh(d, Transform::scaling({0, 1, 1})), std::invalid_argument);
}

}  // namespace
}  // namespace paprsek
