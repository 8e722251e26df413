#include "render/core/frame.h"

#include <nlohmann/json.hpp>

namespace paprsek {

std::string FrameStats::toJson() const {
  nlohmann::ordered_json j = {
      {"width", width},
      {"height", height},
      {"cancelled", cancelled},
      {"rays",
       {{"primary", counters.primaryRays},
        {"shadow", counters.shadowRays},
        {"reflection", counters.reflectionRays},
        {"refraction", counters.refractionRays},
        {"total", counters.totalRays()}}},
      {"intersection_tests", counters.intersectionTests},
      {"time_ms", {{"precompute", precomputeMs}, {"trace", traceMs}, {"total", totalMs}}},
  };
  return j.dump(2);
}

}  // namespace paprsek
