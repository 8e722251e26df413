#include "render/geometry/shape.h"

namespace paprsek {

std::optional<Hit> Solid::intersect(const Ray& ray, float tMin, float tMax,
                                    TraceCounters& counters) const {
  SpanList spans;
  this->spans(ray, spans, counters);
  for (const Span& s : spans) {
    if (s.enter.t > tMin && s.enter.t < tMax) return s.enter;
    if (s.exit.t > tMin && s.exit.t < tMax) return s.exit;
    if (s.exit.t >= tMax) break;
  }
  return std::nullopt;
}

}  // namespace paprsek
