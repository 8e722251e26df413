// The light buffer against testing every sphere: the same rays blocked,
// whatever the light's place among the spheres; its cell look-up lane by
// lane and packet-wide alike.

#include <gtest/gtest.h>

#include <random>

#include "render/fast/light_buffer.h"
#include "render/fast/light_buffer_query.h"

namespace paprsek::fast {
namespace {

using Spheres = std::vector<LightBuffer::Sphere>;

/// `count` spheres of radius `radius` scattered through the box from `lo`
/// to `hi`.
Spheres scattered(int count, Vec3 lo, Vec3 hi, float radius, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0, 1);
  Spheres s;
  for (int i = 0; i < count; ++i) {
    const Vec3 c = lo + (hi - lo) * Vec3{unit(rng), unit(rng), unit(rng)};
    s.push_back({c.x, c.y, c.z, radius * (0.5f + unit(rng))});
  }
  return s;
}

/// Whether any sphere blocks the ray, each tested as the buffer tests them.
bool anySphereBlocks(const Spheres& spheres, const Ray& ray, float tMax) {
  RayPacket<4> r;
  for (int lane = 0; lane < 4; ++lane) r.set(lane, ray);
  r.tMax = tMax;
  for (const LightBuffer::Sphere& s : spheres)
    if (sphereCrossedOf(r, s.x, s.y, s.z, s.radius * s.radius)[0]) return true;
  return false;
}

struct Tally {
  int rays = 0, blocked = 0, mismatches = 0, unanswered = 0;
};

/// Shadow rays as the shader casts them (from points up to kRayEpsilon off
/// a sphere's surface or anywhere in the box, in the direction from the
/// point to the light) in packets of N, against every sphere.
template <int N>
Tally compare(const Spheres& spheres, Vec3 light, Vec3 lo, Vec3 hi, unsigned seed) {
  const auto buffer = LightBuffer::build(spheres, light);
  EXPECT_TRUE(buffer);
  Tally t;
  if (!buffer) return t;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0, 1), signed1(-1, 1);
  TraceCounters c;
  for (int packet = 0; packet < 400; ++packet) {
    RayPacket<N> r;
    Vec3 points[N];
    for (int lane = 0; lane < N; ++lane) {
      Vec3 point = lo + (hi - lo) * Vec3{unit(rng), unit(rng), unit(rng)};
      if (lane % 2 == 0) {  // on a sphere, on the side facing the light
        const LightBuffer::Sphere& s = spheres[size_t(rng() % spheres.size())];
        const Vec3 centre{s.x, s.y, s.z}, toLight = light - centre;
        const Vec3 facing = length(toLight) > 0 ? normalize(toLight) : Vec3{0, 1, 0};
        const Vec3 any = normalize(Vec3{signed1(rng), signed1(rng), signed1(rng)});
        point = centre + normalize(facing + 0.9f * any) * s.radius;
      }
      const Vec3 off = normalize(Vec3{signed1(rng), signed1(rng), signed1(rng)});
      const float distance = length(light - point);
      points[lane] = point + off * (kRayEpsilon * unit(rng));
      r.set(lane, {points[lane], (light - point) / distance});
      r.tMax[lane] = distance - kRayEpsilon;
    }
    const vmask<N> answered = runsToLight(r, light);
    const vmask<N> blocked = blockedInLightBuffer(*buffer, r, answered, c);
    for (int lane = 0; lane < N; ++lane) {
      if (!answered[lane]) {
        ++t.unanswered;
        continue;
      }
      const bool all = anySphereBlocks(spheres, r.ray(lane), r.tMax[lane]);
      ++t.rays, t.blocked += all, t.mismatches += all != bool(blocked[lane]);
    }
  }
  return t;
}

template <class W>
class LightBufferQueries : public testing::Test {};
template <int N>
struct Width {
  static constexpr int value = N;
};
using Widths = testing::Types<Width<4>, Width<8>, Width<16>>;
TYPED_TEST_SUITE(LightBufferQueries, Widths);

TYPED_TEST(LightBufferQueries, BlockTheRaysThatEverySphereTestedBlocks) {
  constexpr int N = TypeParam::value;
  const Vec3 lo{-3, 0, -9}, hi{3, 6, -3};
  const Spheres field = scattered(20000, lo, hi, 0.04f, 1);
  const Spheres few = scattered(300, lo, hi, 0.3f, 2);
  const Vec3 centre = (lo + hi) * 0.5f;
  struct Case {
    const char* what;
    const Spheres& spheres;
    Vec3 light;
    bool someLit = true;
  } cases[] = {
      {"above a field of small spheres", field, {4, 14, 4}},
      {"in the middle of the field", field, centre},
      {"above fewer large spheres", few, {4, 14, 4}},
      {"among them", few, centre + Vec3{0.01f, 0.02f, 0.03f}},
      // Just off a sphere's surface, and inside one: those spheres are
      // tested by every ray (which the first blocks nearly all of, the
      // second all).
      {"just off a sphere", few,
       Vec3{few[0].x, few[0].y, few[0].z} + Vec3{0, few[0].radius * 1.002f, 0}, false},
      {"inside a sphere", few, Vec3{few[1].x, few[1].y, few[1].z}, false},
  };
  for (const Case& k : cases) {
    const Tally t = compare<N>(k.spheres, k.light, lo, hi, 3);
    EXPECT_EQ(t.mismatches, 0) << k.what << ": of " << t.rays << " rays";
    EXPECT_GT(t.blocked, t.rays / 20) << k.what;
    if (k.someLit) {
      EXPECT_LT(t.blocked, t.rays) << k.what;
    }
    EXPECT_EQ(t.unanswered, 0) << k.what;
  }
}

TYPED_TEST(LightBufferQueries, AnswerOnlyRaysThatRunToTheLight) {
  constexpr int N = TypeParam::value;
  const Vec3 light{4, 14, 4}, from{0, 1, -5};
  const float distance = length(light - from);
  const Vec3 towards = (light - from) / distance;
  RayPacket<N> r;
  for (int lane = 0; lane < N; ++lane) r.set(lane, {from, towards}), r.tMax[lane] = distance;
  r.set(1, {from, -towards});                     // away from it
  r.set(2, {from + Vec3{0.01f, 0, 0}, towards});  // passing beside it
  r.tMax[3] = distance + 1;                       // beyond it
  r.tMin[N - 1] = -1;                             // from behind its origin
  r.set(N - 2, {Vec3{0, 1, -5} * 100.0f, normalize(light - Vec3{0, 1, -5} * 100.0f)});  // too far
  const vmask<N> answered = runsToLight(r, light);
  EXPECT_TRUE(answered[0]);
  for (int lane : {1, 2, 3, N - 2, N - 1}) EXPECT_FALSE(answered[lane]) << "lane " << lane;
}

TYPED_TEST(LightBufferQueries, FindTheCellsThatTheBufferFindsOneByOne) {
  constexpr int N = TypeParam::value;
  const auto buffer = LightBuffer::build(scattered(5000, {-3, 0, -9}, {3, 6, -3}, 0.05f, 4),
                                         {1, 2, -5});  // among them: every face used
  ASSERT_TRUE(buffer);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> signed1(-1, 1);
  const float ties[] = {1, -1, 0.5f, 0};
  for (int packet = 0; packet < 500; ++packet) {
    vfloat<N> x, y, z;
    for (int lane = 0; lane < N; ++lane) {
      Vec3 d{signed1(rng), signed1(rng), signed1(rng)};
      if (packet % 5 == 0) d.y = d.x * ties[lane % 4];  // on the faces' edges
      if (packet % 7 == 0) d.z = d.x;
      x[lane] = d.x, y[lane] = d.y, z[lane] = d.z;
    }
    vint<N> begin, end;
    cellsOf<N>(*buffer, x, y, z, vmask<N>(true), begin, end);
    for (int lane = 0; lane < N; ++lane) {
      const auto cell = buffer->cell({x[lane], y[lane], z[lane]});
      ASSERT_EQ(end[lane] - begin[lane], int32_t(cell.size())) << "lane " << lane;
      if (!cell.empty()) {
        EXPECT_EQ(buffer->entries().data() + begin[lane], cell.data()) << "lane " << lane;
      }
    }
  }
}

// A sphere just on the +x side of the edge between the +x and +y faces,
// and a ray through its centre from a point on the +y side whose line
// passes nearly kSlack from the light: seen from the light, the ray's
// points move across the edge. The sphere must be in the cells of both.
TYPED_TEST(LightBufferQueries, FindASphereAcrossAFaceEdgeFromTheRaysOrigin) {
  constexpr int N = TypeParam::value;
  const Vec3 light{0, 0, 0}, centre{0.05f, 0.0499f, 0};
  const auto buffer = LightBuffer::build(Spheres{{centre.x, centre.y, centre.z, 2e-5f}}, light);
  ASSERT_TRUE(buffer);
  ASSERT_LT(centre.y + 2e-5f, centre.x - 2e-5f);  // its box on the +x side
  // Away from the light, turned towards +y by an angle that puts the line
  // 0.9 kSlack from the light.
  const float turn = 0.9f * LightBuffer::kSlack / length(centre);
  const Vec3 out = normalize(centre);
  const Vec3 side = normalize(Vec3{-out.y, out.x, 0});
  const Vec3 away = normalize(out + side * turn);
  const Vec3 origin = centre + away * 5.0f;
  ASSERT_GT(origin.y, origin.x);  // on the +y face
  RayPacket<N> r;
  for (int lane = 0; lane < N; ++lane) r.set(lane, {origin, -away});
  r.tMax = dot(light - origin, -away);
  TraceCounters c;
  const vmask<N> answered = runsToLight(r, light);
  ASSERT_TRUE(answered[0]);
  EXPECT_TRUE(blockedInLightBuffer(*buffer, r, answered, c)[0]);
}

// Its only sphere holds the light: no cell has entries, and every ray
// meets the sphere.
TYPED_TEST(LightBufferQueries, AnswerWithEveryCellEmpty) {
  constexpr int N = TypeParam::value;
  const auto buffer = LightBuffer::build(Spheres{{0, 0, 0, 1}}, {0.1f, 0, 0});
  ASSERT_TRUE(buffer);
  EXPECT_TRUE(buffer->entries().empty());
  RayPacket<N> r;
  for (int lane = 0; lane < N; ++lane) {
    const Vec3 from{float(lane), 3, -2};
    const float distance = length(buffer->light() - from);
    r.set(lane, {from, (buffer->light() - from) / distance}), r.tMax[lane] = distance;
  }
  TraceCounters c;
  const vmask<N> blocked = blockedInLightBuffer(*buffer, r, vmask<N>(true), c);
  EXPECT_TRUE(stdx::all_of(blocked));
}

TEST(LightBuffer, IsNotBuiltWhereManySpheresHoldTheLight) {
  // Every ray would test each of them.
  const Spheres big = scattered(2000, {-3, -3, -3}, {3, 3, 3}, 2.0f, 6);
  EXPECT_FALSE(LightBuffer::build(big, {0.1f, 0.2f, 0.3f}));
  EXPECT_TRUE(LightBuffer::build(big, {0.1f, 0.2f, 100}));
}

TEST(LightBuffer, IsNotBuiltWhereSomeSpheresFillTheLightsView) {
  // The cells are sized for the many small spheres: each large one would
  // cover thousands of them.
  Spheres mixed = scattered(19000, {-3, 0, -9}, {3, 6, -3}, 0.01f, 7);
  const Spheres large = scattered(1000, {-3, 0, -9}, {3, 6, -3}, 1.0f, 8);
  EXPECT_TRUE(LightBuffer::build(mixed, {4, 14, 4}));
  mixed.insert(mixed.end(), large.begin(), large.end());
  EXPECT_FALSE(LightBuffer::build(mixed, {4, 14, 4}));
}

}  // namespace
}  // namespace paprsek::fast
