// Reading and sharing an object's mesh (see MeshReader.h).

#include "scene/loader/MeshReader.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include "geometry/Meshes.h"
#include "geometry/ObjText.h"
#include "geometry/RegularFile.h"
#include "scene/SceneLoader.h"
#include "scene/Text.h"
#include "scene/loader/Messages.h"

namespace shadelab::scene::loader {

static_assert(Budget{}.objFileBytes == geometry::maxObjFileBytes,
              "the OBJ file-size budget's default is the geometry layer's limit");

namespace {

// A built-in mesh as read from the file: the key under which objects share it (also what the
// UI calls it) and how to make it.
struct BuiltinMesh {
    std::string key;
    std::function<geometry::MeshData()> make;
    std::uint64_t mostTriangles; // known before it is built, so the budget is checked first
};

const std::vector<std::string>& builtinMeshNames() {
    static const std::vector<std::string> names{"sphere",   "plane", "cube",  "triangle",
                                                "cylinder", "cone",  "torus", "icosphere",
                                                "teapot",   "tree",  "bush"};
    return names;
}

// The parameters of one parametric form: each optional, each checked where it is read.
class Parameters {
public:
    Parameters(const Validator& check, const Node& node, const std::string& type,
               const std::vector<std::string>& keys)
        : check_(check), node_(node) {
        std::vector<std::string> allowed{"type"};
        allowed.insert(allowed.end(), keys.begin(), keys.end());
        const std::string context = keys.empty() ? " (the " + type + " mesh takes no parameters)"
                                                 : " in a " + type + " mesh";
        check.checkKeys(node, allowed, context);
    }
    int integer(const std::string& key, int fallback, long long min, long long max) const {
        return check_.has(node_, key)
                   ? static_cast<int>(check_.integer(check_.member(node_, key), min, max))
                   : fallback;
    }
    std::uint32_t seed(const std::string& key, std::uint32_t fallback) const {
        return check_.has(node_, key) ? static_cast<std::uint32_t>(check_.integer(
                                            check_.member(node_, key), 0, 4294967295LL))
                                      : fallback;
    }
    bool boolean(const std::string& key, bool fallback) const {
        if (!check_.has(node_, key)) {
            return fallback;
        }
        const Node value = check_.member(node_, key);
        if (!value.value.is_boolean()) {
            check_.wrongType(value, "true or false");
        }
        return value.value.get<bool>();
    }
    float positive(const std::string& key, float fallback) const {
        return check_.has(node_, key)
                   ? check_.ranged(check_.member(node_, key), 0.0, true, unbounded)
                   : fallback;
    }
    void failAt(const std::string& key, const std::string& message) const {
        check_.fail(check_.member(node_, key), message);
    }

private:
    const Validator& check_;
    const Node& node_;
};

// "64 MiB" for a whole number of MiB, else the bytes.
std::string byteSize(std::uint64_t bytes) {
    constexpr std::uint64_t mib = 1024 * 1024;
    return bytes % mib == 0 ? std::to_string(bytes / mib) + " MiB"
                            : std::to_string(bytes) + " bytes";
}

std::string shownFile(const std::filesystem::path& file) {
    return printableWord(file.string(), 256);
}

// Shortest round-trip text of a float, so keys of different parameters never collide.
std::string text(float value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

BuiltinMesh readBuiltinMesh(const Validator& check, const Node& node, const std::string& type) {
    using namespace geometry;
    if (type == "sphere") {
        const Parameters p(check, node, type, {"slices", "stacks"});
        const SphereDesc d{.slices = p.integer("slices", SphereDesc{}.slices, 3, 4096),
                           .stacks = p.integer("stacks", SphereDesc{}.stacks, 2, 4096)};
        return {"sphere " + std::to_string(d.slices) + "x" + std::to_string(d.stacks),
                [d] { return makeSphere(d); },
                2ull * static_cast<std::uint64_t>(d.slices) *
                    static_cast<std::uint64_t>(d.stacks - 1)};
    }
    if (type == "cylinder" || type == "cone") {
        const Parameters p(check, node, type, {"slices", "capped"});
        const bool cone = type == "cone";
        const int slices =
            p.integer("slices", cone ? ConeDesc{}.slices : CylinderDesc{}.slices, 3, 4096);
        const bool capped = p.boolean("capped", cone ? ConeDesc{}.capped : CylinderDesc{}.capped);
        const std::string key = type + " " + std::to_string(slices) + (capped ? "" : " open");
        const auto most = static_cast<std::uint64_t>(slices) * 4u;
        if (cone) {
            return {key, [=] { return makeCone({.slices = slices, .capped = capped}); }, most};
        }
        return {key, [=] { return makeCylinder({.slices = slices, .capped = capped}); }, most};
    }
    if (type == "torus") {
        const Parameters p(check, node, type, {"majorRadius", "minorRadius", "rings", "sides"});
        const TorusDesc d{.majorRadius = p.positive("majorRadius", TorusDesc{}.majorRadius),
                          .minorRadius = p.positive("minorRadius", TorusDesc{}.minorRadius),
                          .rings = p.integer("rings", TorusDesc{}.rings, 3, 4096),
                          .sides = p.integer("sides", TorusDesc{}.sides, 3, 4096)};
        if (!(d.minorRadius < d.majorRadius)) {
            p.failAt(check.has(node, "minorRadius") ? "minorRadius" : "majorRadius",
                     "the tube's radius minorRadius (" + text(d.minorRadius) +
                         ") must be less than majorRadius (" + text(d.majorRadius) +
                         "), or the torus passes through its own axis");
        }
        return {"torus " + std::to_string(d.rings) + "x" + std::to_string(d.sides) + " " +
                    text(d.majorRadius) + "/" + text(d.minorRadius),
                [d] { return makeTorus(d); },
                2ull * static_cast<std::uint64_t>(d.rings) * static_cast<std::uint64_t>(d.sides)};
    }
    if (type == "icosphere") {
        const Parameters p(check, node, type, {"subdivisions"});
        // 7 is 327680 triangles; one more step quadruples that.
        const IcosphereDesc d{.subdivisions =
                                  p.integer("subdivisions", IcosphereDesc{}.subdivisions, 0, 7)};
        return {"icosphere " + std::to_string(d.subdivisions), [d] { return makeIcosphere(d); },
                20ull << (2 * d.subdivisions)};
    }
    if (type == "teapot") {
        const Parameters p(check, node, type, {"tessellation"});
        const TeapotDesc d{.tessellation =
                               p.integer("tessellation", TeapotDesc{}.tessellation, 2, 64)};
        return {"teapot " + std::to_string(d.tessellation), [d] { return makeTeapot(d); },
                64ull * static_cast<std::uint64_t>(d.tessellation) *
                    static_cast<std::uint64_t>(d.tessellation)};
    }
    if (type == "tree" || type == "bush") {
        const Parameters p(check, node, type, {"seed"});
        const std::uint32_t seed = p.seed("seed", TreeDesc{}.seed);
        const std::string key = type + " seed " + std::to_string(seed);
        // The largest of 2000 seeds measured: 712 and 1320 triangles (geometry/Plants.h).
        if (type == "bush") {
            return {key, [seed] { return makeBush({.seed = seed}); }, 800};
        }
        return {key, [seed] { return makeTree({.seed = seed}); }, 1500};
    }
    const Parameters p(check, node, type, {});
    if (type == "plane") {
        return {type, [] { return makePlane(); }, 2};
    }
    if (type == "cube") {
        return {type, [] { return makeCube(); }, 12};
    }
    return {type, [] { return makeTriangle(); }, 1};
}

} // namespace

// "normals" and "creaseDegrees" of a file mesh, each checked where it is written.
geometry::ObjOptions MeshReader::readObjOptions(const Validator& check, const Node& node) {
    geometry::ObjOptions options;
    if (check.has(node, "normals")) {
        options.normals = check.choice(check.member(node, "normals"),
                                       std::vector<std::pair<std::string, geometry::ObjNormals>>{
                                           {"file", geometry::ObjNormals::File},
                                           {"flat", geometry::ObjNormals::Flat},
                                           {"smooth", geometry::ObjNormals::Smooth}},
                                       "normals value");
    }
    if (check.has(node, "creaseDegrees")) {
        const Node crease = check.member(node, "creaseDegrees");
        if (options.normals != geometry::ObjNormals::Smooth) {
            check.failKey(node, "creaseDegrees",
                          "applies only to smooth normals; add \"normals\": \"smooth\" or "
                          "remove it");
        }
        options.creaseDegrees = check.ranged(crease, 0.0, false, 180.0);
    }
    return options;
}

std::string MeshReader::readFileText(const Validator& check, const Node& fileNode,
                                     const std::filesystem::path& file) const {
    const std::string shown = shownFile(file);
    if (source_ == AssetSource::Embedded) {
        // A built-in scene's model is compiled into the binary (scenes/models/), as its
        // images are, so `render NAME` works from any folder.
        const std::vector<std::uint8_t>* bytes = embeddedAsset(file.generic_string());
        if (bytes == nullptr) {
            check.fail(fileNode, "mesh file not found among the built-in scenes' files: " + shown +
                                     "; add it under scenes/models/");
        }
        return std::string(bytes->begin(), bytes->end());
    }
    // Read here, with a size cap and only if it is a regular file, so the OBJ parser never
    // opens anything itself (geometry/RegularFile.h, ObjText.h).
    const std::uint64_t limit = check.budget().objFileBytes;
    try {
        return geometry::readRegularFile(
            file, static_cast<std::size_t>(std::min<std::uint64_t>(limit, SIZE_MAX - 1)));
    } catch (const geometry::FileReadError& ex) {
        using Reason = geometry::FileReadError::Reason;
        if (ex.reason() == Reason::TooLarge) {
            // The path is right; the limit is what to change.
            check.fail(fileNode, "mesh file " + shown + " is larger than " + byteSize(limit) +
                                     ", the limit for an OBJ file; raise it with the "
                                     "environment variable SHADELAB_MAX_OBJ_BYTES=N (bytes)");
        }
        if (ex.reason() == Reason::NotFound) {
            check.fail(fileNode, "mesh file not found: " + shown +
                                     "; check the path, which is relative to the scene "
                                     "file's folder");
        }
        if (ex.reason() == Reason::NotRegular) {
            check.fail(fileNode,
                       "mesh file " + shown + " " + ex.what() + "; give the path of an OBJ file");
        }
        check.fail(fileNode,
                   "cannot read mesh file " + shown + ": " + ex.what() + "; check the path");
    }
}

std::shared_ptr<const geometry::MeshData>
MeshReader::readFile(const Validator& check, const Node& node, std::string& label) {
    check.checkKeys(node, {"file", "normals", "creaseDegrees"}, " in a file mesh");
    const Node fileNode = check.member(node, "file");
    const std::string name = check.string(fileNode);
    if (name.empty()) {
        check.fail(fileNode, "must not be empty; give the path of an OBJ file");
    }
    const geometry::ObjOptions options = readObjOptions(check, node);
    std::filesystem::path file(name);
    if (file.is_relative() && source_ == AssetSource::Disk) {
        file = base_ / file;
    }
    file = file.lexically_normal();
    std::string key;
    if (source_ == AssetSource::Embedded) {
        key = "embedded:" + file.generic_string();
    } else {
        std::error_code ec;
        const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
        key = "file:" + (ec ? file.string() : canonical.string());
    }
    // One file read with other normals is another mesh.
    key += "|normals " + std::to_string(static_cast<int>(options.normals)) + " " +
           std::to_string(options.creaseDegrees);
    label = name;
    if (auto it = meshes_.find(key); it != meshes_.end()) {
        check.charge(node, Resource::Triangles, it->second->indices.size() / 3);
        return it->second;
    }
    std::string text = readFileText(check, fileNode, file);
    try {
        const geometry::ObjText obj = geometry::sanitizeObj(text);
        text = std::string(); // the rewritten copy is all the parser needs
        check.charge(node, Resource::Triangles, obj.triangles);
        std::vector<std::string> read;
        auto mesh =
            std::make_shared<const geometry::MeshData>(geometry::loadObj(obj, options, &read));
        for (const std::string& warning : read) {
            warnings_.push_back("mesh file " + shownFile(file) + ": " + warning);
        }
        meshes_.emplace(key, mesh);
        return mesh;
    } catch (const SceneError&) {
        throw;
    } catch (const std::exception& ex) {
        check.fail(fileNode, "cannot load mesh file " + shownFile(file) + ": " +
                                 escapeControls(ex.what()) +
                                 "; check that it is a valid Wavefront OBJ file");
    }
}

std::shared_ptr<const geometry::MeshData> MeshReader::read(const Validator& check, const Node& node,
                                                           std::string& label) {
    std::string type;
    if (node.value.is_object()) {
        if (check.has(node, "file")) {
            return readFile(check, node, label);
        }
    } else if (!node.value.is_string()) {
        check.wrongType(node, "a mesh: a built-in name such as \"sphere\", {\"type\": \"sphere\", "
                              "\"slices\": S, \"stacks\": T} or {\"file\": \"model.obj\"}");
    }
    const Node typeNode =
        node.value.is_string()
            ? node
            : check.require(node, "type",
                            "add \"type\": \"sphere\" (or another built-in mesh), or use the "
                            "file form {\"file\": \"model.obj\"}");
    type = check.string(typeNode);
    const std::vector<std::string>& builtins = builtinMeshNames();
    if (std::find(builtins.begin(), builtins.end(), type) == builtins.end()) {
        check.fail(typeNode, "unknown mesh " + inQuotes(type) + "; " +
                                 suggestion(type, builtins, "built-in meshes") +
                                 " (or use {\"file\": \"model.obj\"})");
    }
    // The string form is the parametric form with every parameter at its default.
    const nlohmann::json noParameters = nlohmann::json::object({{"type", type}});
    const Node parametric = node.value.is_object() ? node : Node{noParameters, node.path};
    BuiltinMesh builtin = readBuiltinMesh(check, parametric, type);
    label = builtin.key;
    if (auto it = meshes_.find(builtin.key); it != meshes_.end()) {
        check.charge(node, Resource::Triangles, it->second->indices.size() / 3);
        return it->second;
    }
    // Charged before it is built: the largest sphere is 33 million triangles.
    check.charge(node, Resource::Triangles, builtin.mostTriangles);
    geometry::MeshData data = builtin.make();
    auto mesh = std::make_shared<const geometry::MeshData>(std::move(data));
    meshes_.emplace(builtin.key, mesh);
    return mesh;
}

} // namespace shadelab::scene::loader
