#include "render/scene/scene_loader.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <system_error>

#include "render/scene/json_reader.h"
#include "render/scene/scene_fields.h"
#include "render/scene/scene_objects.h"
#include "render/texture/image_io.h"

namespace paprsek {

namespace {

using TexturePtr = std::shared_ptr<const Texture>;

CameraSpec readCamera(const JsonValue& v) {
  v.checkKeys({"eye", "target", "up", "fov"});
  CameraSpec c;
  c.eye = v.at("eye").vec3();
  c.target = v.at("target").vec3();
  c.up = fieldOr(v, "up", c.up, &JsonValue::unitVector);
  if (auto fov = v.find("fov")) {
    c.fovY = fov->number();
    if (!(c.fovY > 0 && c.fovY < 180)) fov->expected("a number in (0, 180)");
  }
  Vec3 view = c.target - c.eye;
  float distance2 = dot(view, view);
  if (!(distance2 >= 1e-12f)) v.at("target").expected("a point different from eye");
  if (!std::isfinite(distance2)) v.at("target").expected("a point at a finite distance from eye");
  if (!(length(cross(normalize(view), c.up)) >= 1e-6f)) {
    if (auto up = v.find("up")) up->expected("a vector not parallel to the view direction");
    v.fail("the default up [0,1,0] is parallel to the view direction; give \"up\"");
  }
  return c;
}

struct Colors {
  Color a, b;
};

// "colors": two surface colours.
Colors readColors(const JsonValue& v) {
  auto c = v.items(2, "an array of 2 colours");
  return {readSurfaceColor(c[0]), readSurfaceColor(c[1])};
}

uint32_t readSeed(const JsonValue& v) {
  return uint32_t(
      fieldOr(v, "seed", int64_t(1), [](const JsonValue& s) { return s.integer(0, UINT32_MAX); }));
}

TexturePtr checkerTexture(const JsonValue& v) {
  v.checkKeys({"type", "colors", "checks"});
  Colors c = readColors(v.at("colors"));
  float checks = fieldOr(v, "checks", 8.0f, &JsonValue::positive);
  return guarded(v, [&] { return std::make_shared<CheckerTexture>(c.a, c.b, checks); });
}

TexturePtr marbleTexture(const JsonValue& v) {
  v.checkKeys({"type", "colors", "frequency", "turbulence", "octaves", "seed"});
  Colors c = readColors(v.at("colors"));
  float frequency = fieldOr(v, "frequency", 4.0f, &JsonValue::positive);
  float turbulence = fieldOr(v, "turbulence", 5.0f, &JsonValue::nonNegative);
  int octaves =
      int(fieldOr(v, "octaves", int64_t(6), [](const JsonValue& o) { return o.integer(1, 12); }));
  uint32_t seed = readSeed(v);
  return guarded(v, [&] {
    return std::make_shared<MarbleTexture>(c.a, c.b, frequency, turbulence, octaves, seed);
  });
}

TexturePtr woodTexture(const JsonValue& v) {
  v.checkKeys({"type", "colors", "rings", "turbulence", "seed"});
  Colors c = readColors(v.at("colors"));
  float rings = fieldOr(v, "rings", 8.0f, &JsonValue::positive);
  float turbulence = fieldOr(v, "turbulence", 1.0f, &JsonValue::nonNegative);
  uint32_t seed = readSeed(v);
  return guarded(v,
                 [&] { return std::make_shared<WoodTexture>(c.a, c.b, rings, turbulence, seed); });
}

class SceneReader {
 public:
  SceneReader(const JsonDocument& doc, std::filesystem::path baseDir)
      : doc_(doc), baseDir_(std::move(baseDir)) {}

  Scene read();

 private:
  void readTextures(const JsonValue& v);
  TexturePtr texture(const JsonValue& v);
  TexturePtr imageTexture(const JsonValue& v);
  void readMaterials(const JsonValue& v);
  Material material(const JsonValue& v);
  PointLight light(const JsonValue& v) const;

  const JsonDocument& doc_;
  std::filesystem::path baseDir_;
  Scene scene_;
  NameTable textureNames_{"texture"};
  std::vector<TexturePtr> textures_;
  NameTable materialNames_{"material"};
  std::map<std::filesystem::path, std::shared_ptr<const Image8>> images_;  // each read once
};

Scene SceneReader::read() {
  JsonValue root = doc_.root();
  root.checkKeys({"name", "description", "camera", "background", "ambient", "max_depth", "textures",
                  "materials", "lights", "objects"});
  scene_.sourcePath = doc_.source();
  scene_.name = std::filesystem::path(doc_.source()).stem().string();
  scene_.name = fieldOr(root, "name", scene_.name, &JsonValue::string);
  if (auto d = root.find("description")) d->string();  // for people only
  if (auto c = root.find("camera")) scene_.camera = readCamera(*c);
  scene_.background = fieldOr(root, "background", scene_.background, readLightColor);
  scene_.ambient = fieldOr(root, "ambient", scene_.ambient, readLightColor);
  scene_.maxDepth = int(fieldOr(root, "max_depth", int64_t(scene_.maxDepth),
                                [](const JsonValue& d) { return d.integer(0, 16); }));
  if (auto t = root.find("textures")) readTextures(*t);
  if (auto m = root.find("materials")) readMaterials(*m);
  if (auto l = root.find("lights"))
    for (const JsonValue& item : l->items()) scene_.lights.push_back(light(item));
  ObjectReader objects(baseDir_, materialNames_);
  for (const JsonValue& item : root.at("objects").items())
    scene_.objects.push_back(objects.read(item));
  return std::move(scene_);
}

void SceneReader::readTextures(const JsonValue& v) {
  for (const auto& [name, t] : v.members()) {
    textures_.push_back(texture(t));
    textureNames_.add(name);
  }
}

TexturePtr SceneReader::texture(const JsonValue& v) {
  size_t type = v.at("type").choice({"image", "checker", "marble", "wood"});
  if (type == 0) return imageTexture(v);
  if (type == 1) return checkerTexture(v);
  return type == 2 ? marbleTexture(v) : woodTexture(v);
}

TexturePtr SceneReader::imageTexture(const JsonValue& v) {
  v.checkKeys({"type", "file", "wrap", "filter"});
  JsonValue file = v.at("file");
  std::filesystem::path path = (baseDir_ / file.string()).lexically_normal();
  auto wrap = WrapMode(fieldOr(v, "wrap", size_t(0), [](const JsonValue& w) {
    return w.choice({"repeat", "clamp"});
  }));
  auto filter = ImageTexture::Filter(fieldOr(v, "filter", size_t(0), [](const JsonValue& f) {
    return f.choice({"bilinear", "nearest"});
  }));
  auto& image = images_[path];
  if (!image) {
    Image8 read = guarded(file, [&] { return readImage(path); });
    if (read.width <= 0 || read.height <= 0) file.fail(path.string() + ": the image is empty");
    image = std::make_shared<const Image8>(std::move(read));
  }
  return guarded(v, [&] { return std::make_shared<ImageTexture>(image, wrap, filter); });
}

void SceneReader::readMaterials(const JsonValue& v) {
  for (const auto& [name, m] : v.members()) {
    scene_.materials.push_back(material(m));
    scene_.materials.back().name = name;
    materialNames_.add(name);
  }
}

Material SceneReader::material(const JsonValue& v) {
  v.checkKeys({"color", "texture", "texture_scale", "texture_offset", "ambient", "diffuse",
               "specular", "specular_color", "shininess", "reflectivity", "transparency", "ior"});
  auto unit = [](const JsonValue& x) { return x.inRange(0, 1); };
  Material m;
  m.color = fieldOr(v, "color", m.color, readSurfaceColor);
  if (auto t = v.find("texture")) m.texture = textures_[textureNames_.lookup(*t)];
  m.textureScale = fieldOr(v, "texture_scale", m.textureScale, &JsonValue::vec2);
  m.textureOffset = fieldOr(v, "texture_offset", m.textureOffset, &JsonValue::vec2);
  m.ambient = fieldOr(v, "ambient", m.ambient, &JsonValue::nonNegative);
  m.diffuse = fieldOr(v, "diffuse", m.diffuse, &JsonValue::nonNegative);
  m.specular = fieldOr(v, "specular", m.specular, &JsonValue::nonNegative);
  m.specularColor = fieldOr(v, "specular_color", m.specularColor, readSurfaceColor);
  m.shininess = fieldOr(v, "shininess", m.shininess, &JsonValue::positive);
  m.reflectivity = fieldOr(v, "reflectivity", m.reflectivity, unit);
  m.transparency = fieldOr(v, "transparency", m.transparency, unit);
  m.ior = fieldOr(v, "ior", m.ior, &JsonValue::positive);
  if (m.reflectivity + m.transparency > 1 + 1e-6f) {
    v.fail("expected reflectivity + transparency <= 1, got " + v.at("reflectivity").text() + " + " +
           v.at("transparency").text());
  }
  return m;
}

PointLight SceneReader::light(const JsonValue& v) const {
  v.checkKeys({"name", "position", "color", "intensity", "motion"});
  PointLight l;
  l.name = fieldOr(v, "name", l.name, &JsonValue::string);
  l.position = v.at("position").vec3();
  l.color = fieldOr(v, "color", l.color, readLightColor);
  l.intensity = fieldOr(v, "intensity", l.intensity, &JsonValue::nonNegative);
  if (auto m = v.find("motion")) l.motion = readMotion(*m);
  return l;
}

}  // namespace

Scene parseScene(std::string_view json, const std::string& sourceName,
                 const std::filesystem::path& baseDir) {
  try {
    JsonDocument doc(json, sourceName);
    return SceneReader(doc, baseDir).read();
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    throw SceneError(sourceName + ": " + e.what());
  }
}

Scene loadScene(const std::filesystem::path& path) {
  std::string source = path.string();
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec))
    throw SceneError(source + ": cannot open file");
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
    text.append(buffer, size_t(in.gcount()));
  if (in.bad()) throw SceneError(source + ": cannot read file");
  return parseScene(text, source, path.parent_path());
}

}  // namespace paprsek
