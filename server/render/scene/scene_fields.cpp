#include "render/scene/scene_fields.h"

#include <cfloat>
#include <cmath>

namespace paprsek {

namespace {

constexpr size_t kListedNames = 20;  // defined names listed in a message
constexpr std::string_view kScaleWhat = "a non-zero number or an array of 3 non-zero numbers";

Vec3 readScale(const JsonValue& v) {
  if (v.isNumber()) {
    float s = v.number();
    if (s == 0) v.expected(kScaleWhat);
    return Vec3{s};
  }
  for (const JsonValue& c : v.items(3, kScaleWhat))
    if (!c.isNumber()) v.expected(kScaleWhat);
  Vec3 s = v.vec3();
  if (s.x == 0 || s.y == 0 || s.z == 0) v.expected(kScaleWhat);
  return s;
}

Transform readStep(const JsonValue& step) {
  if (!step.isObject())
    step.expected(R"(a transform step ({"translate": ...}, {"rotate": ...} or {"scale": ...}))");
  step.checkKeys({"translate", "rotate", "scale"});
  auto members = step.members();
  if (members.size() != 1) step.expected("exactly one of translate, rotate, scale");
  const auto& [key, v] = members[0];
  if (key == "translate") return Transform::translation(v.vec3());
  if (key == "scale") return Transform::scaling(readScale(v));
  v.checkKeys({"axis", "degrees"});
  return Transform::rotation(v.at("axis").unitVector(), v.at("degrees").number());
}

// Finite both ways: no overflowed entries and an invertible linear part.
bool usable(const Transform& t) {
  if (!std::isnormal(t.determinant())) return false;
  for (const Transform& u : {t, t.inverse()}) {
    if (!isFinite(u.point({0, 0, 0}))) return false;
    for (Vec3 axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}})
      if (!isFinite(u.direction(axis))) return false;
  }
  return true;
}

}  // namespace

Color readSurfaceColor(const JsonValue& v) {
  return v.vec3In(0, 1, "an array of 3 numbers in [0, 1]");
}

Color readLightColor(const JsonValue& v) {
  return v.vec3In(0, FLT_MAX, "an array of 3 numbers >= 0");
}

Transform readTransform(const JsonValue& v) {
  Transform t;
  for (const JsonValue& step : v.items()) t = t.then(readStep(step));
  if (!usable(t)) v.expected("steps that compose to a finite, invertible transform");
  return t;
}

Motion readMotion(const JsonValue& v) {
  Motion m;
  if (v.at("type").choice({"orbit", "oscillate"}) == 0) {
    v.checkKeys({"type", "center", "axis", "period", "phase"});
    m.kind = Motion::Kind::Orbit;
    m.center = v.at("center").vec3();
    m.axis = fieldOr(v, "axis", Vec3{0, 1, 0}, &JsonValue::unitVector);
  } else {
    v.checkKeys({"type", "direction", "amplitude", "period", "phase"});
    m.kind = Motion::Kind::Oscillate;
    m.axis = v.at("direction").unitVector();
    m.amplitude = fieldOr(v, "amplitude", 1.0f, &JsonValue::number);
  }
  m.period = v.at("period").positive();
  m.phase = fieldOr(v, "phase", 0.0f, &JsonValue::number);
  return m;
}

void NameTable::add(const std::string& name) {
  index_.emplace(name, names_.size());
  names_.push_back(name);
}

size_t NameTable::lookup(const JsonValue& ref) const {
  if (!ref.isString()) ref.expected("a " + kind_ + " name (a string)");
  std::string name = ref.string();
  auto it = index_.find(name);
  if (it != index_.end()) return it->second;
  std::string defined;
  for (size_t i = 0; i < names_.size() && i < kListedNames; ++i)
    defined += (i ? ", " : "") + names_[i];
  if (names_.size() > kListedNames) defined += ", ...";
  ref.fail("unknown " + kind_ + " \"" + name +
           "\" (defined: " + (defined.empty() ? "none" : defined) + ")");
}

}  // namespace paprsek
