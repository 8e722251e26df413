#include "render/math/transform.h"

#include <cmath>
#include <numbers>

namespace paprsek {

Transform Transform::translation(Vec3 offset) {
  Transform r;
  r.t_ = offset;
  return r;
}

Transform Transform::scaling(Vec3 f) {
  Transform r;
  r.m_[0][0] = f.x, r.m_[1][1] = f.y, r.m_[2][2] = f.z;
  return r;
}

Transform Transform::rotation(Vec3 axis, float degrees) {
  Vec3 a = normalize(axis);
  float rad = degrees * std::numbers::pi_v<float> / 180.0f;
  float c = std::cos(rad), s = std::sin(rad), k = 1 - c;
  Transform r;
  r.m_ = {{{c + a.x * a.x * k, a.x * a.y * k - a.z * s, a.x * a.z * k + a.y * s},
           {a.y * a.x * k + a.z * s, c + a.y * a.y * k, a.y * a.z * k - a.x * s},
           {a.z * a.x * k - a.y * s, a.z * a.y * k + a.x * s, c + a.z * a.z * k}}};
  return r;
}

Transform Transform::then(const Transform& next) const {
  Transform r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.m_[i][j] = next.m_[i][0] * m_[0][j] + next.m_[i][1] * m_[1][j] + next.m_[i][2] * m_[2][j];
  r.t_ = next.point(t_);
  return r;
}

float Transform::determinant() const {
  const auto& m = m_;
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Transform Transform::inverse() const {
  const auto& m = m_;
  float invDet = 1.0f / determinant();
  Transform r;
  r.m_[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * invDet;
  r.m_[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * invDet;
  r.m_[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * invDet;
  r.m_[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * invDet;
  r.m_[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * invDet;
  r.m_[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * invDet;
  r.m_[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * invDet;
  r.m_[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * invDet;
  r.m_[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * invDet;
  r.t_ = -r.direction(t_);
  return r;
}

Vec3 Transform::point(Vec3 p) const { return direction(p) + t_; }

Vec3 Transform::direction(Vec3 d) const {
  return {m_[0][0] * d.x + m_[0][1] * d.y + m_[0][2] * d.z,
          m_[1][0] * d.x + m_[1][1] * d.y + m_[1][2] * d.z,
          m_[2][0] * d.x + m_[2][1] * d.y + m_[2][2] * d.z};
}

Vec3 Transform::transposedDirection(Vec3 n) const {
  return {m_[0][0] * n.x + m_[1][0] * n.y + m_[2][0] * n.z,
          m_[0][1] * n.x + m_[1][1] * n.y + m_[2][1] * n.z,
          m_[0][2] * n.x + m_[1][2] * n.y + m_[2][2] * n.z};
}

Aabb Transform::box(const Aabb& b) const {
  Aabb r;
  if (b.empty()) return r;
  for (int i = 0; i < 8; ++i)
    r.extend(point({i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z}));
  return r;
}

bool Transform::isIdentity() const {
  return t_ == Vec3{} && m_ == Transform{}.m_;
}

bool Transform::isSimilarity() const {
  Vec3 c0{m_[0][0], m_[1][0], m_[2][0]}, c1{m_[0][1], m_[1][1], m_[2][1]},
      c2{m_[0][2], m_[1][2], m_[2][2]};
  float s = dot(c0, c0), tol = 1e-5f * s;
  return std::fabs(dot(c1, c1) - s) < tol && std::fabs(dot(c2, c2) - s) < tol &&
         std::fabs(dot(c0, c1)) < tol && std::fabs(dot(c1, c2)) < tol &&
         std::fabs(dot(c0, c2)) < tol;
}

float Transform::uniformScale() const {
  return std::cbrt(std::fabs(determinant()));
}

}  // namespace paprsek
