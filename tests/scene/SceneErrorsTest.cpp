// SPDX-License-Identifier: MIT
// Malformed scenes: every error is one line "FILE:LINE:COLUMN: PATH: problem; hint".
//
// Each case names where the error must point. Positions are given either literally or as the
// place of a snippet in the text (`at`), so a test reads the way a user reads the file.

#include <filesystem>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include "ErrorTestSupport.h"
#include "scene/SceneLoader.h"

namespace shadelab::scene {
namespace {

const std::string camera = R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]})";
const std::string sphere = R"({"mesh": "sphere", "material": {}})";

// A valid scene with `extra` top-level members and the given objects.
std::string scene(const std::string& extra, const std::string& objects = "[" + sphere + "]") {
    return "{\n  " + camera + ",\n" + (extra.empty() ? "" : "  " + extra + ",\n") +
           "  \"objects\": " + objects + "\n}\n";
}

// A scene whose only object uses `material` inline.
std::string withMaterial(const std::string& material) {
    return scene("", "[\n    {\"mesh\": \"sphere\",\n     \"material\": " + material + "}\n  ]");
}

// A scene whose only object has this transform.
std::string withTransform(const std::string& transform) {
    return scene("", R"([{"mesh": "cube", "material": {}, "transform": )" + transform + "}]");
}

// A scene with these lights.
std::string withLights(const std::string& lights) {
    return scene("\"lights\": " + lights);
}

// --- syntax ----------------------------------------------------------------------------------

TEST(SceneErrors, SyntaxMissingComma) {
    const std::string text = "{\n  \"format\": 1\n  \"name\": \"x\"\n}";
    expectError(text, "3:3", "(top level)", {"syntax error", "unexpected string", "expected '}'"});
}

TEST(SceneErrors, SyntaxTrailingCommaInArray) {
    const std::string text = "{\"camera\": {\"eye\": [0, 0, 5, ], \"target\": [0, 0, 0]}}";
    expectError(text, at(text, "]"), "camera.eye[3]", {"syntax error", "unexpected ']'"});
}

TEST(SceneErrors, SyntaxMissingValue) {
    const std::string text = withMaterial("{\"h\": }");
    expectError(text, at(text, "}}"), "objects[0].material.h",
                {"syntax error", "unexpected '}'", "expected"});
}

TEST(SceneErrors, SyntaxUnexpectedEndOfInput) {
    const std::string text = "{\n  \"format\": 1,\n  \"objects\": [";
    expectError(text, "3:15", "objects[0]", {"unexpected end of input"});
}

TEST(SceneErrors, SyntaxInvalidLiteral) {
    const std::string text = "{\"format\": 1,\n \"name\": tru}";
    expectError(text, "2:10", "name", {"syntax error", "invalid literal", "true, false, null"});
    EXPECT_EQ(errorOf(text).find("last read"), std::string::npos);
}

TEST(SceneErrors, SyntaxEmptyFile) {
    expectError("", "1:1", "(top level)", {"unexpected end of input"});
}

TEST(SceneErrors, ColumnsCountCharactersNotBytes) {
    const std::string text = "{\"name\": \"caf\xC3\xA9\", \"x\": 1 2}";
    expectError(text, "1:25", "(top level)", {"syntax error", "unexpected number"});
}

TEST(SceneErrors, DuplicateKey) {
    const std::string text = scene("\"name\": \"a\",\n  \"name\": \"b\"");
    expectError(text, at(text, "\"name\"", 2), "name", {"duplicate key 'name'"});
}

// --- the top level ---------------------------------------------------------------------------

TEST(SceneErrors, TopLevelMustBeAnObject) {
    expectError("\n  [1, 2]", "2:3", "(top level)", {"expected a JSON object", "an array of 2"});
}

TEST(SceneErrors, UnknownFormatRevision) {
    const std::string text = scene("\"format\": 2");
    expectError(text, at(text, "2"), "format", {"unsupported format revision 2", "reads format 1"});
}

TEST(SceneErrors, FormatWithWrongType) {
    const std::string text = scene("\"format\": \"1\"");
    expectError(text, at(text, "\"1\""), "format", {"expected", "got a string (\"1\")"});
}

TEST(SceneErrors, UnknownTopLevelKeyWithSuggestion) {
    const std::string text = scene("\"backgorund\": [0, 0, 0]");
    expectError(text, at(text, "\"backgorund\""), "backgorund",
                {"unknown key", "did you mean 'background'?"});
}

TEST(SceneErrors, MissingCamera) {
    const std::string text = "{\n  \"objects\": [" + sphere + "]}";
    expectError(text, "1:1", "(top level)", {"missing required key 'camera'", "\"eye\""});
}

TEST(SceneErrors, MissingObjects) {
    const std::string text = "{" + camera + "}";
    expectError(text, "1:1", "(top level)", {"missing required key 'objects'"});
}

TEST(SceneErrors, NoObjects) {
    const std::string text = scene("", "[ ]");
    expectError(text, at(text, "[ ]"), "objects", {"at least one object"});
}

TEST(SceneErrors, SizeOutOfRange) {
    const std::string text = scene("\"size\": [1280, 0]");
    expectError(text, "3:18", "size[1]", {"must be in [1, 16384], got 0"});
    const std::string big = scene("\"size\": [20000, 10]");
    expectError(big, at(big, "20000"), "size[0]", {"must be in [1, 16384], got 20000"});
}

TEST(SceneErrors, SizeMustBeWholeNumbers) {
    const std::string text = scene("\"size\": [640.5, 480]");
    expectError(text, at(text, "640.5"), "size[0]", {"whole number", "640.5"});
}

TEST(SceneErrors, SizeMustBeAPair) {
    const std::string text = scene("\"size\": [640]");
    expectError(text, at(text, "[640]"), "size",
                {"expected an array of 2 integers", "got an array of 1 element"});
}

TEST(SceneErrors, BackgroundAboveOne) {
    const std::string text = scene("\"background\": [0, 1.5, 0]");
    expectError(text, at(text, "1.5"), "background[1]", {"must be in [0, 1], got 1.5"});
}

TEST(SceneErrors, NegativeAmbient) {
    const std::string text = scene("\"ambient\": -1");
    expectError(text, at(text, "-1"), "ambient", {"must be >= 0, got -1"});
}

TEST(SceneErrors, UnknownColorSpace) {
    const std::string text = scene("\"colorSpace\": \"sRGB\"");
    expectError(text, at(text, "\"sRGB\""), "colorSpace",
                {"unknown colour space 'sRGB'", "did you mean 'srgb'?", "'linear', 'srgb'"});
}

TEST(SceneErrors, EmptyName) {
    const std::string text = scene("\"name\": \"\"");
    expectError(text, at(text, "\"\""), "name", {"must not be empty"});
}

TEST(SceneErrors, NumberTooLargeForAFloat) {
    const std::string text = withMaterial("{\"h\": 1e39}");
    expectError(text, at(text, "1e39"), "objects[0].material.h", {"too large"});
}

// --- camera ----------------------------------------------------------------------------------

std::string withCamera(const std::string& cameraObject) {
    return "{\n  \"camera\": " + cameraObject + ",\n  \"objects\": [" + sphere + "]\n}";
}

TEST(SceneErrors, UnknownCameraKey) {
    const std::string text = withCamera(R"({"eye": [0, 0, 5], "target": [0, 0, 0], "fov": 45})");
    expectError(text, at(text, "\"fov\""), "camera.fov", {"unknown key", "did you mean 'fovY'?"});
}

TEST(SceneErrors, CameraWithoutEye) {
    const std::string text = withCamera(R"({"target": [0, 0, 0]})");
    expectError(text, "2:13", "camera", {"missing required key 'eye'"});
}

TEST(SceneErrors, TargetEqualsEye) {
    const std::string text = withCamera(R"({"eye": [1, 2, 3], "target": [1, 2, 3]})");
    expectError(text, at(text, "[1, 2, 3]", 2), "camera.target", {"must differ from eye"});
}

TEST(SceneErrors, UpParallelToView) {
    const std::string text =
        withCamera(R"({"eye": [0, 8, 0], "target": [0, 0, 0], "up": [0, 2, 0]})");
    expectError(text, at(text, "[0, 2, 0]"), "camera.up", {"parallel to the viewing direction"});
}

TEST(SceneErrors, DefaultUpParallelToView) {
    const std::string text = withCamera(R"({"eye": [0, 8, 0], "target": [0, 0, 0]})");
    expectError(text, at(text, "[0, 0, 0]"), "camera.target", {"default up", "\"up\""});
}

TEST(SceneErrors, ZeroUp) {
    const std::string text =
        withCamera(R"({"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 0, 0]})");
    expectError(text, at(text, "[0, 0, 0]", 2), "camera.up", {"must not be zero"});
}

TEST(SceneErrors, FovOutOfRange) {
    const std::string text = withCamera(R"({"eye": [0, 0, 5], "target": [0, 0, 0], "fovY": 180})");
    expectError(text, at(text, "180"), "camera.fovY", {"strictly between 0 and 180", "got 180"});
}

TEST(SceneErrors, FovAsString) {
    const std::string text = withCamera(R"({"eye": [0, 0, 5], "target": [0, 0, 0], "fovY": "60"})");
    expectError(text, at(text, "\"60\""), "camera.fovY",
                {"expected a number, got a string (\"60\")"});
}

TEST(SceneErrors, FarNotBeyondNear) {
    const std::string text =
        withCamera(R"({"eye": [0, 0, 5], "target": [0, 0, 0], "near": 10, "far": 5})");
    expectError(text, at(text, "5}"), "camera.far", {"must be greater than near (10), got 5"});
}

TEST(SceneErrors, NearNotPositive) {
    const std::string text = withCamera(R"({"eye": [0, 0, 5], "target": [0, 0, 0], "near": 0})");
    expectError(text, at(text, "0}"), "camera.near", {"must be > 0, got 0"});
}

TEST(SceneErrors, EyeWithTwoComponents) {
    const std::string text = withCamera(R"({"eye": [0, 5], "target": [0, 0, 0]})");
    expectError(text, at(text, "[0, 5]"), "camera.eye",
                {"expected an array of 3 numbers", "got an array of 2 elements"});
}

TEST(SceneErrors, EyeComponentWrongType) {
    const std::string text = withCamera(R"({"eye": [0, null, 5], "target": [0, 0, 0]})");
    expectError(text, at(text, "null"), "camera.eye[1]", {"expected a number, got null"});
}

// --- lights ----------------------------------------------------------------------------------

TEST(SceneErrors, UnknownLightType) {
    const std::string text = withLights(R"([{"type": "spott", "position": [0, 0, 0]}])");
    expectError(text, at(text, "\"spott\""), "lights[0].type",
                {"unknown light type 'spott'", "did you mean 'spot'"});
}

TEST(SceneErrors, LightWithoutType) {
    const std::string text =
        withLights(R"([{"type": "point", "position": [0, 0, 0]}, {"color": 1}])");
    expectError(text, at(text, "{\"color\""), "lights[1]", {"missing required key 'type'"});
}

TEST(SceneErrors, MisspelledLightKey) {
    const std::string text = withLights(R"([{"type": "point", "positon": [0, 0, 0]}])");
    expectError(text, at(text, "\"positon\""), "lights[0].positon",
                {"unknown key", "did you mean 'position'?"});
}

TEST(SceneErrors, DirectionOnAPointLight) {
    const std::string text =
        withLights(R"([{"type": "point", "position": [0, 0, 0], "direction": [0, -1, 0]}])");
    expectError(text, at(text, "\"direction\""), "lights[0].direction",
                {"unknown key for a point light", "belongs to directional and spot lights"});
}

TEST(SceneErrors, AttenuationAllZero) {
    const std::string text =
        withLights(R"([{"type": "point", "position": [0, 0, 0], "attenuation": [0, 0, 0]}])");
    expectError(text, at(text, "[0, 0, 0]", 3), "lights[0].attenuation", {"must not all be 0"});
}

TEST(SceneErrors, NegativeAttenuation) {
    const std::string text =
        withLights(R"([{"type": "point", "position": [0, 0, 0], "attenuation": [1, -0.5, 0]}])");
    expectError(text, at(text, "-0.5"), "lights[0].attenuation[1]", {"must be >= 0, got -0.5"});
}

TEST(SceneErrors, ZeroLightDirection) {
    const std::string text = withLights(R"([{"type": "directional", "direction": [0, 0, 0]}])");
    expectError(text, at(text, "[0, 0, 0]", 2), "lights[0].direction", {"must not be zero"});
}

TEST(SceneErrors, TooManyLights) {
    std::string lights = "[";
    for (int i = 0; i < 17; ++i) {
        lights += std::string(i == 0 ? "" : ", ") + R"({"type": "point", "position": [0, 0, 0]})";
    }
    const std::string text = withLights(lights + "]");
    expectError(
        text, at(text, "[{"), "lights",
        {"over the lights budget: this asks for 17 lights, and the scene may use 16 in all"});
}

// --- materials -------------------------------------------------------------------------------

TEST(SceneErrors, NegativeShininess) {
    const std::string text = scene("", R"([)" + sphere + ", " + sphere + R"(,
    {"mesh": "sphere", "material": {"model": "phong", "h": -3}}])");
    expectError(text, at(text, "-3"), "objects[2].material.h", {"must be >= 0, got -3"});
}

TEST(SceneErrors, NegativeShininessLiteralPosition) {
    const std::string text = withMaterial("{\"h\": -3}");
    // Line 5 is `     "material": {"h": -3}}`; the value starts in column 24.
    expectError(text, "5:24", "objects[0].material.h", {"must be >= 0, got -3"});
}

TEST(SceneErrors, UnknownMaterialKey) {
    const std::string text = withMaterial(R"({"model": "phong", "shininess": 10})");
    expectError(text, at(text, "\"shininess\""), "objects[0].material.shininess",
                {"unknown key", "'h'", "'roughness'"});
}

TEST(SceneErrors, MisspelledMaterialParameter) {
    const std::string text = withMaterial(R"({"model": "cook-torrance", "rougness": 0.2})");
    expectError(text, at(text, "\"rougness\""), "objects[0].material.rougness",
                {"unknown key", "did you mean 'roughness'?"});
}

TEST(SceneErrors, UnknownModel) {
    const std::string text = withMaterial(R"({"model": "phogn"})");
    expectError(text, at(text, "\"phogn\""), "objects[0].material.model",
                {"unknown model 'phogn'", "did you mean 'phong'?", "'cook-torrance'",
                 "'ashikhmin-shirley'"});
}

TEST(SceneErrors, UnknownShading) {
    const std::string text = withMaterial(R"({"shading": "smooth"})");
    expectError(text, at(text, "\"smooth\""), "objects[0].material.shading",
                {"unknown shading 'smooth'", "'flat', 'gouraud', 'phong'"});
}

TEST(SceneErrors, UnknownDistribution) {
    const std::string text = withMaterial(R"({"model": "cook-torrance", "distribution": "gxx"})");
    expectError(text, at(text, "\"gxx\""), "objects[0].material.distribution",
                {"unknown distribution 'gxx'", "did you mean 'ggx'?", "'beckmann'"});
}

TEST(SceneErrors, ZeroRoughness) {
    const std::string text = withMaterial(R"({"roughness": 0})");
    expectError(text, at(text, "0}"), "objects[0].material.roughness",
                {"must be > 0 and <= 1, got 0"});
}

TEST(SceneErrors, RoughnessAboveOne) {
    const std::string text = withMaterial(R"({"roughness": 1.5})");
    expectError(text, at(text, "1.5"), "objects[0].material.roughness",
                {"must be > 0 and <= 1, got 1.5"});
}

TEST(SceneErrors, FresnelAboveOne) {
    const std::string text = withMaterial(R"({"f0": [0.5, 0.5, 1.2]})");
    expectError(text, at(text, "1.2"), "objects[0].material.f0[2]", {"must be in [0, 1], got 1.2"});
}

TEST(SceneErrors, StraussParametersInUnitRange) {
    const std::string text = withMaterial(R"({"model": "strauss", "metalness": 2})");
    expectError(text, at(text, "2}"), "objects[0].material.metalness",
                {"must be in [0, 1], got 2"});
}

TEST(SceneErrors, WardAlphaPositive) {
    const std::string text = withMaterial(R"({"model": "ward", "alphaY": 0})");
    expectError(text, at(text, "0}"), "objects[0].material.alphaY", {"must be > 0, got 0"});
}

TEST(SceneErrors, NegativeAshikhminExponent) {
    const std::string text = withMaterial(R"({"nv": -1})");
    expectError(text, at(text, "-1"), "objects[0].material.nv", {"must be >= 0, got -1"});
}

TEST(SceneErrors, ColourAsString) {
    const std::string text = withMaterial(R"({"rd": "blue"})");
    expectError(text, at(text, "\"blue\""), "objects[0].material.rd",
                {"expected a colour: [r, g, b] or one number", "got a string (\"blue\")"});
}

TEST(SceneErrors, NegativeColourComponent) {
    const std::string text = withMaterial(R"({"rs": [1, 1, -0.25]})");
    expectError(text, at(text, "-0.25"), "objects[0].material.rs[2]", {"must be >= 0, got -0.25"});
}

TEST(SceneErrors, NamedMaterialPath) {
    const std::string text = scene(R"("materials": {"lecture-blue": {"h": true}})");
    expectError(text, at(text, "true"), "materials.lecture-blue.h",
                {"expected a number, got true"});
}

TEST(SceneErrors, MaterialNameWithSpacesIsQuotedInThePath) {
    const std::string text = scene(R"("materials": {"my blue": {"rd": -1}})");
    expectError(text, at(text, "-1"), "materials[\"my blue\"].rd", {"must be >= 0, got -1"});
}

TEST(SceneErrors, UnknownMaterialReference) {
    const std::string text = scene(R"("materials": {"lecture-blue": {}, "red": {"rd": [1, 0, 0]}})",
                                   R"([{"mesh": "sphere", "material": "lecture-blu"}])");
    expectError(text, at(text, "\"lecture-blu\""), "objects[0].material",
                {"unknown material 'lecture-blu'", "did you mean 'lecture-blue'?", "'red'"});
}

TEST(SceneErrors, MaterialReferenceWithoutNamedMaterials) {
    const std::string text = scene("", R"([{"mesh": "sphere", "material": "blue"}])");
    expectError(text, at(text, "\"blue\""), "objects[0].material",
                {"unknown material 'blue'", "no named materials"});
}

// --- objects, meshes -------------------------------------------------------------------------

TEST(SceneErrors, MisspelledObjectKey) {
    const std::string text = scene("", R"([{"mesh": "sphere", "materail": {}}])");
    expectError(text, at(text, "\"materail\""), "objects[0].materail",
                {"unknown key", "did you mean 'material'?"});
}

TEST(SceneErrors, ObjectWithoutMesh) {
    const std::string text = scene("", R"([)" + sphere + R"(, {"material": {}}])");
    expectError(text, at(text, "{\"material\""), "objects[1]", {"missing required key 'mesh'"});
}

TEST(SceneErrors, ObjectWithoutMaterial) {
    const std::string text = scene("", R"([{"mesh": "sphere"}])");
    expectError(text, at(text, "{\"mesh\""), "objects[0]", {"missing required key 'material'"});
}

TEST(SceneErrors, UnknownMeshName) {
    const std::string text = scene("", R"([{"mesh": "spehre", "material": {}}])");
    expectError(text, at(text, "\"spehre\""), "objects[0].mesh",
                {"unknown mesh 'spehre'", "did you mean 'sphere'?", "'plane', 'cube', 'triangle'"});
}

TEST(SceneErrors, UnknownParametricMeshType) {
    const std::string text = scene("", R"([{"mesh": {"type": "dodecahedron"}, "material": {}}])");
    expectError(text, at(text, "\"dodecahedron\""), "objects[0].mesh.type",
                {"unknown mesh 'dodecahedron'"});
}

TEST(SceneErrors, TooFewSlices) {
    const std::string text =
        scene("", R"([{"mesh": {"type": "sphere", "slices": 2, "stacks": 8}, "material": {}}])");
    expectError(text, at(text, "2,"), "objects[0].mesh.slices", {"must be in [3, 4096], got 2"});
}

TEST(SceneErrors, StacksMustBeWhole) {
    const std::string text =
        scene("", R"([{"mesh": {"type": "sphere", "stacks": 7.5}, "material": {}}])");
    expectError(text, at(text, "7.5"), "objects[0].mesh.stacks", {"whole number"});
}

TEST(SceneErrors, CubeTakesNoParameters) {
    const std::string text =
        scene("", R"([{"mesh": {"type": "cube", "slices": 4}, "material": {}}])");
    expectError(text, at(text, "\"slices\""), "objects[0].mesh.slices",
                {"unknown key", "takes no parameters"});
}

TEST(SceneErrors, MeshWithWrongType) {
    const std::string text = scene("", R"([{"mesh": 3, "material": {}}])");
    expectError(text, at(text, "3,"), "objects[0].mesh", {"expected a mesh", "got the number 3"});
}

TEST(SceneErrors, MissingMeshFile) {
    const std::filesystem::path base = std::filesystem::path("some") / "dir";
    const std::string text =
        scene("", R"([{"mesh": {"file": "models/missing.obj"}, "material": {}}])");
    std::string message;
    try {
        parseScene(text, "t.json", base);
    } catch (const SceneError& error) {
        message = error.what();
    }
    const std::string resolved = (base / "models" / "missing.obj").string();
    EXPECT_EQ(message.rfind("t.json:" + at(text, "\"models/") + ": objects[0].mesh.file: ", 0), 0u)
        << message;
    EXPECT_NE(message.find("mesh file not found: " + resolved), std::string::npos) << message;
}

// --- transforms ------------------------------------------------------------------------------

TEST(SceneErrors, TransformNotAList) {
    const std::string text = withTransform(R"({"translate": [1, 0, 0]})");
    expectError(text, at(text, "{\"translate\""), "objects[0].transform",
                {"expected a list of transform steps", "got an object"});
}

TEST(SceneErrors, StepWithTwoKeys) {
    const std::string text = withTransform(R"([{"translate": [1, 0, 0], "scale": 2}])");
    expectError(text, at(text, "{\"translate\""), "objects[0].transform[0]",
                {"exactly one key", "has 2"});
}

TEST(SceneErrors, EmptyStep) {
    const std::string text = withTransform(R"([{"scale": 2}, {}])");
    expectError(text, at(text, "{}]"), "objects[0].transform[1]", {"exactly one key", "has 0"});
}

TEST(SceneErrors, MisspelledStep) {
    const std::string text = withTransform(R"([{"rotat": {"axis": [0, 1, 0], "degrees": 5}}])");
    expectError(text, at(text, "\"rotat\""), "objects[0].transform[0].rotat",
                {"unknown key", "did you mean 'rotate'?"});
}

TEST(SceneErrors, ZeroScale) {
    const std::string text = withTransform(R"([{"scale": 0}])");
    expectError(text, at(text, "0}"), "objects[0].transform[0].scale", {"must not be 0"});
    const std::string vector = withTransform(R"([{"scale": [1, 0, 1]}])");
    expectError(vector, at(vector, "0, 1]"), "objects[0].transform[0].scale[1]", {"must not be 0"});
}

TEST(SceneErrors, ZeroRotationAxis) {
    const std::string text = withTransform(R"([{"rotate": {"axis": [0, 0, 0], "degrees": 5}}])");
    expectError(text, at(text, "[0, 0, 0], \"deg"), "objects[0].transform[0].rotate.axis",
                {"must not be zero"});
}

TEST(SceneErrors, RotateWithoutDegrees) {
    const std::string text = withTransform(R"([{"rotate": {"axis": [0, 1, 0]}}])");
    expectError(text, at(text, "{\"axis\""), "objects[0].transform[0].rotate",
                {"missing required key 'degrees'"});
}

TEST(SceneErrors, SpinWithDegrees) {
    const std::string text = withTransform(R"([{"spin": {"axis": [0, 1, 0], "degrees": 5}}])");
    expectError(text, at(text, "\"degrees\""), "objects[0].transform[0].spin.degrees",
                {"unknown key", "'degreesPerSecond'"});
}

// --- files and names -------------------------------------------------------------------------

TEST(SceneErrors, MissingSceneFile) {
    const std::filesystem::path file = std::filesystem::path("no") / "such" / "scene.json";
    try {
        loadSceneFile(file);
        ADD_FAILURE() << "expected an error";
    } catch (const SceneError& error) {
        EXPECT_EQ(std::string(error.what()),
                  file.string() + ": cannot read scene file: no such file; check the path");
    }
}

TEST(SceneErrors, MissingJsonPathIsAFileError) {
    try {
        loadScene("missing-scene.json");
        ADD_FAILURE() << "expected an error";
    } catch (const SceneError& error) {
        EXPECT_NE(std::string(error.what()).find("cannot read scene file"), std::string::npos);
    }
}

TEST(SceneErrors, UnknownSceneName) {
    try {
        loadScene("four-sphere");
        ADD_FAILURE() << "expected an error";
    } catch (const SceneError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("neither a scene file nor a built-in scene"), std::string::npos)
            << message;
        EXPECT_NE(message.find("did you mean 'four-spheres'?"), std::string::npos) << message;
        EXPECT_NE(message.find("'triangle'"), std::string::npos) << message;
    }
}

TEST(SceneErrors, FileLabelAppearsInMessages) {
    try {
        parseScene("{", "scenes/x.json", ".");
        ADD_FAILURE() << "expected an error";
    } catch (const SceneError& error) {
        EXPECT_EQ(std::string(error.what()).rfind("scenes/x.json:1:2: ", 0), 0u) << error.what();
    }
}

} // namespace
} // namespace shadelab::scene
