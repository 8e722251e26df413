// Scene loading errors: every case gives its exact message, naming the file,
// the JSON pointer of the field and what was expected.

#include <gtest/gtest.h>

#include <filesystem>

#include "render/scene/scene_loader.h"

namespace paprsek {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(PAPRSEK_SOURCE_DIR) / "tests/data/scenes";

std::string errorOf(const std::string& json) {
  try {
    parseScene(json, "x.json", kData);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(loaded)";
}

// A scene with materials "red" and "glass" and the given objects.
std::string objectsError(const std::string& objects) {
  return errorOf(R"({"materials": {"red": {}, "glass": {}}, "objects": [)" + objects + "]}");
}

std::string materialError(const std::string& material) {
  return errorOf(R"({"materials": {"m": )" + material + R"(}, "objects": []})");
}

std::string textureError(const std::string& texture) {
  return errorOf(R"({"textures": {"t": )" + texture + R"(}, "objects": []})");
}

std::string cameraError(const std::string& camera) {
  return errorOf(R"({"camera": )" + camera + R"(, "objects": []})");
}

std::string lightError(const std::string& light) {
  return errorOf(R"({"lights": [)" + light + R"(], "objects": []})");
}

std::string sphereWith(const std::string& extra) {
  return R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "red")" + extra + "}";
}

const std::string kBox = R"({"type": "box", "min": [0, 0, 0], "max": [1, 1, 1]})";

// --- File and syntax -------------------------------------------------------

TEST(SceneErrors, CannotOpenFile) {
  try {
    loadScene("/nonexistent/x.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.json: cannot open file");
  }
}

TEST(SceneErrors, SyntaxErrorGivesLineAndColumn) {
  EXPECT_EQ(errorOf("{\n  \"objects\": [1,,]\n}"),
            "x.json: line 2, column 17: syntax error while parsing value - unexpected ','; "
            "expected '[', '{', or a literal");
}

TEST(SceneErrors, TruncatedInput) {
  EXPECT_EQ(errorOf(R"({"objects": [)"),
            "x.json: line 1, column 14: syntax error while parsing value - unexpected end of "
            "input; expected '[', '{', or a literal");
}

TEST(SceneErrors, DuplicateField) {
  EXPECT_EQ(errorOf(R"({"objects": [{"type": "sphere", "radius": 1, "radius": 2}]})"),
            "x.json: /objects/0/radius: duplicate field");
}

TEST(SceneErrors, NestingLimit) {
  std::string pointer = "/objects";
  for (int i = 0; i < 26; ++i) pointer += "/0";  // shortened to about 60 characters
  EXPECT_EQ(errorOf(R"({"objects": )" + std::string(200000, '[')),
            "x.json: " + pointer + "/...: nested deeper than 512 levels");
}

TEST(SceneErrors, TopLevelMustBeAnObject) {
  EXPECT_EQ(errorOf("[1]"), "x.json: expected an object, got [1]");
}

TEST(SceneErrors, MissingObjects) { EXPECT_EQ(errorOf("{}"), "x.json: missing field \"objects\""); }

TEST(SceneErrors, ObjectsMustBeAnArray) {
  EXPECT_EQ(errorOf(R"({"objects": {}})"), "x.json: /objects: expected an array, got {}");
}

TEST(SceneErrors, UnknownTopLevelField) {
  EXPECT_EQ(errorOf(R"({"objects": [], "light": []})"),
            "x.json: /light: unknown field (expected one of: name, description, camera, "
            "background, ambient, max_depth, textures, materials, lights, objects)");
}

TEST(SceneErrors, NameMustBeAString) {
  EXPECT_EQ(errorOf(R"({"name": 5, "objects": []})"), "x.json: /name: expected a string, got 5");
}

TEST(SceneErrors, DescriptionMustBeAString) {
  EXPECT_EQ(errorOf(R"({"description": ["a"], "objects": []})"),
            "x.json: /description: expected a string, got [\"a\"]");
}

TEST(SceneErrors, MaxDepthOutOfRange) {
  EXPECT_EQ(errorOf(R"({"max_depth": 17, "objects": []})"),
            "x.json: /max_depth: expected an integer in [0, 16], got 17");
}

TEST(SceneErrors, MaxDepthNotAnInteger) {
  EXPECT_EQ(errorOf(R"({"max_depth": 2.5, "objects": []})"),
            "x.json: /max_depth: expected an integer in [0, 16], got 2.5");
}

TEST(SceneErrors, NegativeBackground) {
  EXPECT_EQ(errorOf(R"({"background": [-1, 0, 0], "objects": []})"),
            "x.json: /background: expected an array of 3 numbers >= 0, got [-1,0,0]");
}

TEST(SceneErrors, DeeplyNestedValueIsShortened) {
  std::string deep = std::string(500, '[') + std::string(500, ']');
  EXPECT_EQ(errorOf(R"({"objects": [)" + deep + "]}"),
            "x.json: /objects/0: expected an object, got [[[[...]]]]");
}

TEST(SceneErrors, LongValueIsShortened) {
  EXPECT_EQ(errorOf(R"({"name": [")" + std::string(1000, 'a') + R"("], "objects": []})"),
            "x.json: /name: expected a string, got [\"" + std::string(58, 'a') + "...");
}

// --- Numbers and vectors ----------------------------------------------------

TEST(SceneErrors, UnknownObjectField) {
  std::string ok = sphereWith("");
  EXPECT_EQ(objectsError(ok + "," + ok + "," + ok +
                         R"(, {"type": "sphere", "center": [0, 0, 0], "radious": 1})"),
            "x.json: /objects/3/radious: unknown field (expected one of: type, name, center, "
            "radius, material, transform, motion)");
}

TEST(SceneErrors, MissingField) {
  EXPECT_EQ(objectsError(R"({"type": "sphere", "center": [0, 0, 0], "material": "red"})"),
            "x.json: /objects/0: missing field \"radius\"");
}

TEST(SceneErrors, NegativeRadius) {
  EXPECT_EQ(
      objectsError(R"({"type": "sphere", "center": [0, 0, 0], "radius": -1, "material": "red"})"),
      "x.json: /objects/0/radius: expected a positive number, got -1");
}

TEST(SceneErrors, VectorOfWrongType) {
  EXPECT_EQ(objectsError(R"({"type": "sphere", "center": "abc", "radius": 1, "material": "red"})"),
            "x.json: /objects/0/center: expected an array of 3 numbers, got \"abc\"");
}

TEST(SceneErrors, VectorOfWrongLength) {
  EXPECT_EQ(objectsError(R"({"type": "sphere", "center": [1, 2], "radius": 1, "material": "red"})"),
            "x.json: /objects/0/center: expected an array of 3 numbers, got [1,2]");
}

TEST(SceneErrors, VectorWithAString) {
  EXPECT_EQ(
      objectsError(R"({"type": "sphere", "center": [1, "2", 3], "radius": 1, "material": "red"})"),
      "x.json: /objects/0/center: expected an array of 3 numbers, got [1,\"2\",3]");
}

TEST(SceneErrors, InfiniteNumber) {
  EXPECT_EQ(objectsError(R"({"type": "sphere", "center": [0, 0, 0], "radius": 1e999})"),
            "x.json: /objects/0/radius: expected a finite number, got 1e999");
}

TEST(SceneErrors, InfiniteVectorComponent) {
  EXPECT_EQ(objectsError(R"({"type": "sphere", "center": [0, -1e999, 0], "radius": 1})"),
            "x.json: /objects/0/center/1: expected a finite number, got -1e999");
}

TEST(SceneErrors, NumberBeyondFloatRange) {
  EXPECT_EQ(objectsError(
                R"({"type": "sphere", "center": [0, 0, 0], "radius": 1e300, "material": "red"})"),
            "x.json: /objects/0/radius: expected a number of magnitude at most 3.4e38, got 1e+300");
}

TEST(SceneErrors, PositiveNumberThatRoundsToZero) {
  EXPECT_EQ(objectsError(
                R"({"type": "sphere", "center": [0, 0, 0], "radius": 1e-60, "material": "red"})"),
            "x.json: /objects/0/radius: expected a positive number, got 1e-60");
}

// --- Objects ------------------------------------------------------------------

TEST(SceneErrors, ObjectMustBeAnObject) {
  EXPECT_EQ(objectsError("3"), "x.json: /objects/0: expected an object, got 3");
}

TEST(SceneErrors, MissingType) {
  EXPECT_EQ(objectsError(R"({"radius": 1})"), "x.json: /objects/0: missing field \"type\"");
}

TEST(SceneErrors, UnknownObjectType) {
  EXPECT_EQ(objectsError(R"({"type": "cube"})"),
            "x.json: /objects/0/type: expected one of \"sphere\", \"plane\", \"triangle\", "
            "\"box\", \"cylinder\", \"mesh\", \"csg\", got \"cube\"");
}

TEST(SceneErrors, UnknownMaterial) {
  EXPECT_EQ(objectsError(R"({"type": "sphere", "center": [0, 0, 0], "radius": 1,
                             "material": "gold"})"),
            "x.json: /objects/0/material: unknown material \"gold\" (defined: red, glass)");
}

TEST(SceneErrors, UnknownMaterialWithNoneDefined) {
  EXPECT_EQ(errorOf(R"({"objects": [{"type": "box", "min": [0, 0, 0], "max": [1, 1, 1],
                                     "material": "gold"}]})"),
            "x.json: /objects/0/material: unknown material \"gold\" (defined: none)");
}

TEST(SceneErrors, MaterialNameMustBeAString) {
  EXPECT_EQ(objectsError(R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": 3})"),
            "x.json: /objects/0/material: expected a material name (a string), got 3");
}

TEST(SceneErrors, MissingMaterial) {
  EXPECT_EQ(objectsError(R"({"type": "sphere", "center": [0, 0, 0], "radius": 1})"),
            "x.json: /objects/0: missing field \"material\"");
}

TEST(SceneErrors, ObjectNameMustBeAString) {
  EXPECT_EQ(objectsError(sphereWith(R"(, "name": 1)")),
            "x.json: /objects/0/name: expected a string, got 1");
}

TEST(SceneErrors, PlaneWithZeroNormal) {
  EXPECT_EQ(objectsError(R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 0],
                             "material": "red"})"),
            "x.json: /objects/0/normal: expected a non-zero vector, got [0,0,0]");
}

TEST(SceneErrors, PlaneUAxisParallelToNormal) {
  EXPECT_EQ(objectsError(R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0],
                             "u_axis": [0, -3, 0], "material": "red"})"),
            "x.json: /objects/0/u_axis: expected a vector not parallel to normal, got [0,-3,0]");
}

TEST(SceneErrors, DegenerateTriangle) {
  EXPECT_EQ(objectsError(R"({"type": "triangle", "vertices": [[0, 0, 0], [1, 1, 1], [2, 2, 2]],
                             "material": "red"})"),
            "x.json: /objects/0/vertices: expected 3 points not on one line, got "
            "[[0,0,0],[1,1,1],[2,2,2]]");
}

TEST(SceneErrors, TriangleWithTwoVertices) {
  EXPECT_EQ(objectsError(R"({"type": "triangle", "vertices": [[0, 0, 0], [1, 1, 1]],
                             "material": "red"})"),
            "x.json: /objects/0/vertices: expected an array of 3 points, got [[0,0,0],[1,1,1]]");
}

TEST(SceneErrors, TriangleWithBadUvs) {
  EXPECT_EQ(objectsError(R"({"type": "triangle", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                             "uvs": [[0, 0]], "material": "red"})"),
            "x.json: /objects/0/uvs: expected an array of 3 [u, v] pairs, got [[0,0]]");
}

TEST(SceneErrors, BoxMinNotBelowMax) {
  EXPECT_EQ(objectsError(R"({"type": "box", "min": [0, 0, 0], "max": [1, 0, 1],
                             "material": "red"})"),
            "x.json: /objects/0/max: expected a point greater than min on every axis, got "
            "[1,0,1]");
}

TEST(SceneErrors, CylinderWithCoincidentEnds) {
  EXPECT_EQ(objectsError(R"({"type": "cylinder", "base": [1, 1, 1], "top": [1, 1, 1],
                             "radius": 1, "material": "red"})"),
            "x.json: /objects/0/top: expected a point different from base, got [1,1,1]");
}

TEST(SceneErrors, MissingMeshNamesItsPath) {
  std::string e = objectsError(R"({"type": "mesh", "file": "meshes/none.obj", "material": "red"})");
  std::string path = (kData / "meshes/none.obj").string();
  EXPECT_EQ(e.rfind("x.json: /objects/0/file: " + path, 0), 0u) << e;
}

TEST(SceneErrors, CsgOperandMustBeASolid) {
  std::string ok = sphereWith("");
  EXPECT_EQ(objectsError(ok + "," + ok + R"(, {"type": "csg", "op": "union", "material": "red",
                         "left": {"type": "mesh", "file": "meshes/tetra.obj"}, "right": )" +
                         kBox + "}"),
            "x.json: /objects/2/left: a csg operand must be a closed solid (sphere, plane, box, "
            "cylinder or csg), got mesh");
}

TEST(SceneErrors, CsgOperandMayNotMove) {
  EXPECT_EQ(objectsError(R"({"type": "csg", "op": "union", "material": "red", "right": )" + kBox +
                         R"(, "left": {"type": "sphere", "center": [0, 0, 0], "radius": 1,
                         "motion": {"type": "orbit", "center": [0, 0, 0], "period": 1}}})"),
            "x.json: /objects/0/left/motion: motion is allowed on top-level objects only");
}

TEST(SceneErrors, CsgUnknownOperation) {
  EXPECT_EQ(objectsError(R"({"type": "csg", "op": "xor", "material": "red", "left": )" + kBox +
                         ", \"right\": " + kBox + "}"),
            "x.json: /objects/0/op: expected one of \"union\", \"intersection\", "
            "\"difference\", got \"xor\"");
}

TEST(SceneErrors, CsgMissingOperand) {
  EXPECT_EQ(
      objectsError(R"({"type": "csg", "op": "union", "material": "red", "left": )" + kBox + "}"),
      "x.json: /objects/0: missing field \"right\"");
}

TEST(SceneErrors, CsgOperandWithoutAnyMaterial) {
  EXPECT_EQ(objectsError(R"({"type": "csg", "op": "union", "left": )" + kBox +
                         ", \"right\": " + kBox + "}"),
            "x.json: /objects/0/left: missing field \"material\"");
}

TEST(SceneErrors, CsgNestingLimit) {
  std::string object = kBox;
  for (int i = 0; i < 65; ++i)
    object = R"({"type": "csg", "op": "union", "left": )" + object + ", \"right\": " + kBox + "}";
  std::string path = "/objects/0";
  for (int i = 0; i < 64; ++i) path += "/left";
  EXPECT_EQ(objectsError(object), "x.json: " + path + ": csg nesting deeper than 64 levels");
}

// --- Transforms -------------------------------------------------------------

TEST(SceneErrors, TransformMustBeAnArray) {
  EXPECT_EQ(objectsError(sphereWith(R"(, "transform": {"translate": [1, 2, 3]})")),
            "x.json: /objects/0/transform: expected an array, got {\"translate\":[1,2,3]}");
}

TEST(SceneErrors, TransformStepMustBeAnObject) {
  EXPECT_EQ(objectsError(sphereWith(R"(, "transform": [3])")),
            "x.json: /objects/0/transform/0: expected a transform step ({\"translate\": ...}, "
            "{\"rotate\": ...} or {\"scale\": ...}), got 3");
}

TEST(SceneErrors, TransformStepWithTwoOperations) {
  EXPECT_EQ(objectsError(sphereWith(R"(, "transform": [{"translate": [1, 0, 0], "scale": 2}])")),
            "x.json: /objects/0/transform/0: expected exactly one of translate, rotate, scale, "
            "got {\"translate\":[1,0,0],\"scale\":2}");
}

TEST(SceneErrors, UnknownTransformStep) {
  EXPECT_EQ(objectsError(sphereWith(R"(, "transform": [{"scale": 1}, {"shear": 1}])")),
            "x.json: /objects/0/transform/1/shear: unknown field (expected one of: translate, "
            "rotate, scale)");
}

TEST(SceneErrors, ZeroScale) {
  EXPECT_EQ(objectsError(sphereWith(R"(, "transform": [{"scale": [1, 0, 1]}])")),
            "x.json: /objects/0/transform/0/scale: expected a non-zero number or an array of 3 "
            "non-zero numbers, got [1,0,1]");
}

TEST(SceneErrors, ZeroRotationAxis) {
  EXPECT_EQ(
      objectsError(sphereWith(R"(, "transform": [{"rotate": {"axis": [0, 0, 0], "degrees": 5}}])")),
      "x.json: /objects/0/transform/0/rotate/axis: expected a non-zero vector, got [0,0,0]");
}

TEST(SceneErrors, RotationWithoutDegrees) {
  EXPECT_EQ(objectsError(sphereWith(R"(, "transform": [{"rotate": {"axis": [0, 1, 0]}}])")),
            "x.json: /objects/0/transform/0/rotate: missing field \"degrees\"");
}

TEST(SceneErrors, SingularTransform) {
  EXPECT_EQ(objectsError(sphereWith(R"(, "transform": [{"scale": 1e-20}, {"scale": 1e-20}])")),
            "x.json: /objects/0/transform: expected steps that compose to a finite, invertible "
            "transform, got [{\"scale\":1e-20},{\"scale\":1e-20}]");
}

// --- Motion -----------------------------------------------------------------

TEST(SceneErrors, UnknownMotionType) {
  EXPECT_EQ(objectsError(sphereWith(R"(, "motion": {"type": "spin"})")),
            "x.json: /objects/0/motion/type: expected one of \"orbit\", \"oscillate\", got "
            "\"spin\"");
}

TEST(SceneErrors, MotionPeriodMustBePositive) {
  EXPECT_EQ(objectsError(
                sphereWith(R"(, "motion": {"type": "orbit", "center": [0, 0, 0], "period": 0})")),
            "x.json: /objects/0/motion/period: expected a positive number, got 0");
}

TEST(SceneErrors, MotionMissingPeriod) {
  EXPECT_EQ(
      objectsError(sphereWith(R"(, "motion": {"type": "oscillate", "direction": [1, 0, 0]})")),
      "x.json: /objects/0/motion: missing field \"period\"");
}

TEST(SceneErrors, OrbitWithOscillateField) {
  EXPECT_EQ(objectsError(sphereWith(R"(, "motion": {"type": "orbit", "center": [0, 0, 0],
                                        "period": 1, "amplitude": 2})")),
            "x.json: /objects/0/motion/amplitude: unknown field (expected one of: type, center, "
            "axis, period, phase)");
}

TEST(SceneErrors, OscillateWithZeroDirection) {
  EXPECT_EQ(lightError(R"({"position": [0, 0, 0], "motion": {"type": "oscillate",
                           "direction": [0, 0, 0], "period": 1}})"),
            "x.json: /lights/0/motion/direction: expected a non-zero vector, got [0,0,0]");
}

// --- Camera -----------------------------------------------------------------

TEST(SceneErrors, CameraMissingEye) {
  EXPECT_EQ(cameraError(R"({"target": [0, 0, 0]})"), "x.json: /camera: missing field \"eye\"");
}

TEST(SceneErrors, CameraEyeAtTarget) {
  EXPECT_EQ(cameraError(R"({"eye": [1, 2, 3], "target": [1, 2, 3]})"),
            "x.json: /camera/target: expected a point different from eye, got [1,2,3]");
}

TEST(SceneErrors, CameraUpParallelToView) {
  EXPECT_EQ(cameraError(R"({"eye": [0, 0, 0], "target": [0, 5, 0], "up": [0, 2, 0]})"),
            "x.json: /camera/up: expected a vector not parallel to the view direction, got "
            "[0,2,0]");
}

TEST(SceneErrors, CameraDefaultUpParallelToView) {
  EXPECT_EQ(cameraError(R"({"eye": [0, 0, 0], "target": [0, -5, 0]})"),
            "x.json: /camera: the default up [0,1,0] is parallel to the view direction; give "
            "\"up\"");
}

TEST(SceneErrors, CameraZeroUp) {
  EXPECT_EQ(cameraError(R"({"eye": [0, 0, 0], "target": [0, 0, 1], "up": [0, 0, 0]})"),
            "x.json: /camera/up: expected a non-zero vector, got [0,0,0]");
}

TEST(SceneErrors, CameraFovOutOfRange) {
  EXPECT_EQ(cameraError(R"({"eye": [0, 0, 0], "target": [0, 0, 1], "fov": 180})"),
            "x.json: /camera/fov: expected a number in (0, 180), got 180");
}

TEST(SceneErrors, UnknownCameraField) {
  EXPECT_EQ(cameraError(R"({"eye": [0, 0, 0], "target": [0, 0, 1], "fovy": 50})"),
            "x.json: /camera/fovy: unknown field (expected one of: eye, target, up, fov)");
}

// --- Lights -----------------------------------------------------------------

TEST(SceneErrors, LightMissingPosition) {
  EXPECT_EQ(lightError(R"({"color": [1, 1, 1]})"), "x.json: /lights/0: missing field \"position\"");
}

TEST(SceneErrors, NegativeLightIntensity) {
  EXPECT_EQ(lightError(R"({"position": [0, 0, 0], "intensity": -1})"),
            "x.json: /lights/0/intensity: expected a number >= 0, got -1");
}

TEST(SceneErrors, NegativeLightColor) {
  EXPECT_EQ(lightError(R"({"position": [0, 0, 0], "color": [2, -0.5, 1]})"),
            "x.json: /lights/0/color: expected an array of 3 numbers >= 0, got [2,-0.5,1]");
}

TEST(SceneErrors, UnknownLightField) {
  EXPECT_EQ(lightError(R"({"position": [0, 0, 0], "radius": 1})"),
            "x.json: /lights/0/radius: unknown field (expected one of: name, position, color, "
            "intensity, motion)");
}

// --- Materials --------------------------------------------------------------

TEST(SceneErrors, UnknownMaterialField) {
  EXPECT_EQ(materialError(R"({"colour": [1, 0, 0]})"),
            "x.json: /materials/m/colour: unknown field (expected one of: color, texture, "
            "texture_scale, texture_offset, ambient, diffuse, specular, specular_color, "
            "shininess, reflectivity, transparency, ior)");
}

TEST(SceneErrors, MaterialColorAboveOne) {
  EXPECT_EQ(materialError(R"({"color": [2, 0, 0]})"),
            "x.json: /materials/m/color: expected an array of 3 numbers in [0, 1], got [2,0,0]");
}

TEST(SceneErrors, ReflectivityOutOfRange) {
  EXPECT_EQ(materialError(R"({"reflectivity": 1.5})"),
            "x.json: /materials/m/reflectivity: expected a number in [0, 1], got 1.5");
}

TEST(SceneErrors, ReflectivityPlusTransparencyAboveOne) {
  EXPECT_EQ(materialError(R"({"reflectivity": 0.6, "transparency": 0.5})"),
            "x.json: /materials/m: expected reflectivity + transparency <= 1, got 0.6 + 0.5");
}

TEST(SceneErrors, ShininessMustBePositive) {
  EXPECT_EQ(materialError(R"({"shininess": 0})"),
            "x.json: /materials/m/shininess: expected a positive number, got 0");
}

TEST(SceneErrors, NegativeDiffuse) {
  EXPECT_EQ(materialError(R"({"diffuse": -0.5})"),
            "x.json: /materials/m/diffuse: expected a number >= 0, got -0.5");
}

TEST(SceneErrors, TextureScaleOfWrongLength) {
  EXPECT_EQ(materialError(R"({"texture_scale": [1]})"),
            "x.json: /materials/m/texture_scale: expected an array of 2 numbers, got [1]");
}

TEST(SceneErrors, UnknownTexture) {
  EXPECT_EQ(materialError(R"({"texture": "bricks"})"),
            "x.json: /materials/m/texture: unknown texture \"bricks\" (defined: none)");
}

TEST(SceneErrors, MaterialsMustBeAnObject) {
  EXPECT_EQ(errorOf(R"({"materials": [], "objects": []})"),
            "x.json: /materials: expected an object, got []");
}

TEST(SceneErrors, PointerEscapesSlashAndTilde) {
  EXPECT_EQ(errorOf(R"({"materials": {"a/b~c": {"ior": 0}}, "objects": []})"),
            "x.json: /materials/a~1b~0c/ior: expected a positive number, got 0");
}

// --- Textures ---------------------------------------------------------------

TEST(SceneErrors, UnknownTextureType) {
  EXPECT_EQ(textureError(R"({"type": "noise"})"),
            "x.json: /textures/t/type: expected one of \"image\", \"checker\", \"marble\", "
            "\"wood\", got \"noise\"");
}

TEST(SceneErrors, UnknownTextureField) {
  EXPECT_EQ(textureError(R"({"type": "checker", "colors": [[0, 0, 0], [1, 1, 1]], "size": 2})"),
            "x.json: /textures/t/size: unknown field (expected one of: type, colors, checks)");
}

TEST(SceneErrors, MissingTextureNamesItsPath) {
  std::string e = textureError(R"({"type": "image", "file": "textures/none.png"})");
  std::string path = (kData / "textures/none.png").string();
  EXPECT_EQ(e.rfind("x.json: /textures/t/file: " + path, 0), 0u) << e;
}

TEST(SceneErrors, BadWrapMode) {
  EXPECT_EQ(textureError(R"({"type": "image", "file": "textures/quad2x2.png", "wrap": "mirror"})"),
            "x.json: /textures/t/wrap: expected one of \"repeat\", \"clamp\", got \"mirror\"");
}

TEST(SceneErrors, BadFilter) {
  EXPECT_EQ(textureError(R"({"type": "image", "file": "textures/quad2x2.png", "filter": 1})"),
            "x.json: /textures/t/filter: expected one of \"bilinear\", \"nearest\", got 1");
}

TEST(SceneErrors, CheckerNeedsPositiveChecks) {
  EXPECT_EQ(textureError(R"({"type": "checker", "colors": [[0, 0, 0], [1, 1, 1]], "checks": 0})"),
            "x.json: /textures/t/checks: expected a positive number, got 0");
}

TEST(SceneErrors, TextureNeedsTwoColors) {
  EXPECT_EQ(textureError(R"({"type": "checker", "colors": [[1, 1, 1]]})"),
            "x.json: /textures/t/colors: expected an array of 2 colours, got [[1,1,1]]");
}

TEST(SceneErrors, TextureColorAboveOne) {
  EXPECT_EQ(textureError(R"({"type": "wood", "colors": [[0, 0, 0], [0, 0, 2]]})"),
            "x.json: /textures/t/colors/1: expected an array of 3 numbers in [0, 1], got [0,0,2]");
}

TEST(SceneErrors, MarbleOctavesOutOfRange) {
  EXPECT_EQ(textureError(R"({"type": "marble", "colors": [[0, 0, 0], [1, 1, 1]], "octaves": 13})"),
            "x.json: /textures/t/octaves: expected an integer in [1, 12], got 13");
}

TEST(SceneErrors, NegativeSeed) {
  EXPECT_EQ(textureError(R"({"type": "marble", "colors": [[0, 0, 0], [1, 1, 1]], "seed": -1})"),
            "x.json: /textures/t/seed: expected an integer in [0, 4294967295], got -1");
}

TEST(SceneErrors, NegativeTurbulence) {
  EXPECT_EQ(textureError(R"({"type": "wood", "colors": [[0, 0, 0], [1, 1, 1]],
                             "turbulence": -2})"),
            "x.json: /textures/t/turbulence: expected a number >= 0, got -2");
}

}  // namespace
}  // namespace paprsek
