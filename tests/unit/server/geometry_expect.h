#pragma once
// Shared expectations of the geometry tests.

#include <gtest/gtest.h>

#include <limits>

#include "render/math/vec.h"

namespace paprsek::testing_support {

inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr float kEps = 1e-5f;

#define EXPECT_VEC3_NEAR(a, b, eps)      \
  do {                                   \
    const Vec3 a_ = (a), b_ = (b);       \
    EXPECT_NEAR(a_.x, b_.x, eps) << "x"; \
    EXPECT_NEAR(a_.y, b_.y, eps) << "y"; \
    EXPECT_NEAR(a_.z, b_.z, eps) << "z"; \
  } while (0)

#define EXPECT_UV_NEAR(a, b, eps)        \
  do {                                   \
    const Vec2 a_ = (a), b_ = (b);       \
    EXPECT_NEAR(a_.x, b_.x, eps) << "u"; \
    EXPECT_NEAR(a_.y, b_.y, eps) << "v"; \
  } while (0)

}  // namespace paprsek::testing_support
