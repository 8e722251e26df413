#include "render/core/settings.h"

#include <string>

namespace paprsek {
namespace {

std::optional<std::string> outOfRange(const char* field, int value, int lo, int hi) {
  if (value >= lo && value <= hi) return std::nullopt;
  return std::string(field) + ": expected " + std::to_string(lo) + ".." + std::to_string(hi) +
         ", got " + std::to_string(value);
}

}  // namespace

std::optional<std::string> RenderSettings::validate() const {
  if (auto e = outOfRange("width", width, 1, kMaxDimension)) return e;
  if (auto e = outOfRange("height", height, 1, kMaxDimension)) return e;
  if (auto e = outOfRange("max depth", maxDepth, 0, kMaxDepth)) return e;
  if (auto e = outOfRange("samples per axis", samplesPerAxis, 1, kMaxSamplesPerAxis)) return e;
  if (packetWidth != 1 && packetWidth != 4 && packetWidth != 8 && packetWidth != 16)
    return "packet width: expected 1, 4, 8 or 16, got " + std::to_string(packetWidth);
  if (scale != 1 && scale != 2 && scale != 4)
    return "scale: expected 1, 2 or 4, got " + std::to_string(scale);
  if (auto e = subsample.validate()) return "subsampling " + *e;
  return std::nullopt;
}

std::optional<std::string> SubsampleSettings::validate() const {
  if (auto e = outOfRange("grid width", gridWidth, 1, kMaxGridDimension)) return e;
  if (auto e = outOfRange("grid height", gridHeight, 1, kMaxGridDimension)) return e;
  if (auto e = outOfRange("grid depth", depth, 0, kMaxGridDepth)) return e;
  if (!(contrast >= 0 && contrast <= 1))
    return "contrast: expected 0..1, got " + std::to_string(contrast);
  if (!(edgeContrast >= 0 && edgeContrast <= 1))
    return "edge contrast: expected 0..1, got " + std::to_string(edgeContrast);
  return std::nullopt;
}

}  // namespace paprsek
