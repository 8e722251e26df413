// paprsek-texgen: generates the project's shipped bitmap textures from code,
// so every bitmap in scenes/textures/ is reproducible bit for bit.
//
// Regenerate them from the repository root (with the build in build/):
//   build/server/paprsek-texgen bricks scenes/textures/bricks.png --size 256
//   build/server/paprsek-texgen tiles scenes/textures/tiles.jpg --size 256
// Other patterns: marble, wood, checker, earth-like. The file name's extension
// (.png, .jpg, .jpeg) picks the format; --seed and --quality default to 1 and 90.
//
// Patterns are functions of texture coordinates (u right, v up, as in
// render/texture/texture.h), sampled at texel centres. All but earth-like
// tile seamlessly; earth-like wraps in u only, for a sphere.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "render/texture/image_io.h"
#include "render/texture/texture.h"

namespace {

using namespace paprsek;
using Pattern = std::function<Color(Vec2 uv, uint32_t seed)>;

uint32_t hash(uint32_t a, uint32_t b, uint32_t seed) {
  uint32_t h = seed * 0x9e3779b9U ^ a * 0x85ebca6bU ^ b * 0xc2b2ae35U;
  h ^= h >> 16, h *= 0x7feb352dU, h ^= h >> 15, h *= 0x846ca68bU, h ^= h >> 16;
  return h;
}

float unitHash(uint32_t a, uint32_t b, uint32_t seed) {
  return float(hash(a, b, seed) >> 8) / 16777216.0f;
}

float smoothstep(float e0, float e1, float x) {
  float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

// Noise with period 1 in u and v: four copies offset by a period, blended.
float tileNoise(Vec2 uv, float frequency, uint32_t seed) {
  Vec2 p = uv * frequency;
  float n00 = gradientNoise(p, seed), n10 = gradientNoise(p - Vec2{frequency, 0}, seed);
  float n01 = gradientNoise(p - Vec2{0, frequency}, seed);
  float n11 = gradientNoise(p - Vec2{frequency, frequency}, seed);
  float bottom = n00 + (n10 - n00) * uv.x, top = n01 + (n11 - n01) * uv.x;
  return bottom + (top - bottom) * uv.y;
}

// Distance in uv from a point to its cell's nearest edge, for a grid of cells.
float edgeDistance(float fx, float fy, float cellW, float cellH) {
  return std::min(std::min(fx, 1 - fx) * cellW, std::min(fy, 1 - fy) * cellH);
}

// Running-bond brick wall: 4 bricks across, 8 courses, each brick its own red.
Color bricks(Vec2 uv, uint32_t seed) {
  constexpr int kAcross = 4, kCourses = 8;
  float y = uv.y * kCourses;
  int row = int(std::floor(y));
  float x = uv.x * kAcross + (row % 2 ? 0.5f : 0.0f);
  int col = int(std::floor(x));
  float edge = edgeDistance(x - float(col), y - float(row), 1.0f / kAcross, 1.0f / kCourses);
  float grain = tileNoise(uv, 48, seed + 1) * 0.5f + tileNoise(uv, 96, seed + 2) * 0.5f;
  if (edge < 0.007f) return Color{0.66f, 0.63f, 0.58f} * (0.9f + 0.12f * grain);
  float tint = unitHash(uint32_t(col % kAcross), uint32_t(row), seed);
  Color base = lerp(Color{0.50f, 0.16f, 0.10f}, Color{0.72f, 0.30f, 0.18f}, tint);
  float bevel = 0.75f + 0.25f * smoothstep(0.007f, 0.02f, edge);
  float soot = 0.85f + 0.15f * tileNoise(uv, 6, seed + 3);
  return base * (bevel * soot * (0.92f + 0.16f * grain));
}

// Glazed ceramic tiles, 4 x 4, each a colour with an inlaid diamond of another.
Color tiles(Vec2 uv, uint32_t seed) {
  static const Color kPalette[] = {{0.10f, 0.32f, 0.68f}, {0.05f, 0.55f, 0.55f},
                                   {0.85f, 0.62f, 0.12f}, {0.75f, 0.28f, 0.15f},
                                   {0.20f, 0.55f, 0.22f}, {0.92f, 0.90f, 0.84f}};
  constexpr int kTiles = 4, kColours = 6;
  float x = uv.x * kTiles, y = uv.y * kTiles;
  int col = int(std::floor(x)), row = int(std::floor(y));
  float fx = x - float(col), fy = y - float(row);
  float edge = edgeDistance(fx, fy, 1.0f / kTiles, 1.0f / kTiles);
  float mottle = tileNoise(uv, 24, seed + 1);
  if (edge < 0.008f) return Color{0.55f, 0.52f, 0.47f} * (0.9f + 0.1f * mottle);
  uint32_t h = hash(uint32_t(col), uint32_t(row), seed);
  Color body = kPalette[h % kColours],
        inlay = kPalette[(h % kColours + 1 + (h >> 8) % 5) % kColours];
  float diamond = std::fabs(fx - 0.5f) + std::fabs(fy - 0.5f);
  Color c = diamond < 0.32f ? inlay : (diamond < 0.36f ? Color(0.95f) : body);
  float glaze = 0.93f + 0.05f * (fy - fx) + 0.06f * mottle;  // light from the top left
  float bevel = 0.7f + 0.3f * smoothstep(0.008f, 0.03f, edge);
  return c * (glaze * bevel);
}

// Oceans, land and ice caps from fractal noise that wraps in u.
Color earthLike(Vec2 uv, uint32_t seed) {
  float height = 0, amplitude = 0.5f, frequency = 4;
  for (int octave = 0; octave < 6; ++octave, amplitude *= 0.5f, frequency *= 2) {
    Vec2 p = uv * frequency;
    float a = gradientNoise(p, seed), b = gradientNoise(p - Vec2{frequency, 0}, seed);
    height += amplitude * (a + (b - a) * uv.x);
  }
  float latitude = std::fabs(uv.y - 0.5f) * 2;
  if (latitude > 0.86f - 0.3f * height) return Color{0.93f, 0.95f, 0.97f};
  if (height < 0.02f) {
    float depth = smoothstep(-0.45f, 0.02f, height);
    return lerp(Color{0.02f, 0.08f, 0.30f}, Color{0.10f, 0.40f, 0.65f}, depth);
  }
  float desert = 0.7f * (1 - smoothstep(0.1f, 0.4f, latitude + 0.3f * height));
  Color lowland = lerp(Color{0.20f, 0.50f, 0.18f}, Color{0.76f, 0.66f, 0.38f}, desert);
  return lerp(lowland, Color{0.45f, 0.35f, 0.25f}, smoothstep(0.1f, 0.45f, height));
}

// The library's procedural textures are a few floats each: built per sample.
const std::map<std::string, Pattern> kPatterns = {
    {"bricks", bricks},
    {"tiles", tiles},
    {"earth-like", earthLike},
    {"checker",
     [](Vec2 uv, uint32_t) {
       return CheckerTexture({0.9f, 0.9f, 0.9f}, {0.15f, 0.15f, 0.15f}, 8).sample(uv);
     }},
    {"marble",
     [](Vec2 uv, uint32_t seed) {
       return MarbleTexture({0.92f, 0.91f, 0.88f}, {0.25f, 0.28f, 0.33f}, 3, 0.9f, 6, seed)
           .sample(uv);
     }},
    {"wood",  // rings centred below the bitmap and stretched along v, like a plank
     [](Vec2 uv, uint32_t seed) {
       return WoodTexture({0.78f, 0.56f, 0.32f}, {0.50f, 0.30f, 0.14f}, 30, 0.5f, seed)
           .sample({uv.x * 0.8f - 0.4f, uv.y * 0.25f + 0.5f});
     }},
};

Image8 bake(const Pattern& pattern, uint32_t seed, int size) {
  Image8 image(size, size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      Vec2 uv{(float(i) + 0.5f) / float(size), (float(j) + 0.5f) / float(size)};
      storeColor(image.at(i, size - 1 - j), pattern(uv, seed));  // j counts rows from the bottom
    }
  return image;
}

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> names;
  for (const auto& entry : kPatterns) names.push_back(entry.first);

  CLI::App app{"Generates Paprsek's bitmap textures from code."};
  std::string name, output;
  int size = 256, quality = 90;
  uint32_t seed = 1;
  app.add_option("pattern", name, "What to draw")->required()->check(CLI::IsMember(names));
  app.add_option("output", output, "Output file: .png, .jpg or .jpeg")->required();
  app.add_option("--size", size, "Width and height in pixels")->check(CLI::Range(8, 4096));
  app.add_option("--seed", seed, "Seed of the pattern's noise and colours");
  app.add_option("--quality", quality, "JPEG quality")->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);

  std::string ext = lowerExtension(output);
  if (ext != ".png" && ext != ".jpg" && ext != ".jpeg") {
    std::fprintf(stderr, "paprsek-texgen: %s: expected a .png, .jpg or .jpeg name\n",
                 output.c_str());
    return 2;
  }
  try {
    Image8 image = bake(kPatterns.at(name), seed, size);
    if (ext == ".png")
      writePng(output, image);
    else
      writeJpeg(output, image, quality);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "paprsek-texgen: %s\n", e.what());
    return 1;
  }
  return 0;
}
