#include "render/core/frame.h"

#include <nlohmann/json.hpp>

namespace paprsek {
namespace {

nlohmann::ordered_json subsampleJson(const SubsampleStats& s) {
  using grid::CellFill;
  auto cells = [&](CellFill f) { return s.cellsByFill[size_t(f)]; };
  return {
      {"samples", s.samples},
      {"pixels", {{"traced", s.pixelsTraced}, {"interpolated", s.pixelsInterpolated}}},
      {"cells",
       {{"interpolated", cells(CellFill::Interpolate)},
        {"textured", cells(CellFill::Textured)},
        {"traced", cells(CellFill::Traced)},
        {"corner_filled", cells(CellFill::Corner)},
        {"exact", s.exactCells},
        {"edge", s.edgeCells},
        {"blended", s.blendedCells}}},
      {"strayed_pixels", s.strayedPixels},
      {"deepest_level", s.deepestLevel},
      {"time_ms", {{"samples", s.sampleMs}, {"split", s.splitMs}, {"fill", s.fillMs}}},
  };
}

}  // namespace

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
  if (subsample) j["subsample"] = subsampleJson(*subsample);
  return j.dump(2);
}

}  // namespace paprsek
