// SPDX-License-Identifier: MIT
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
    if (type == "bush") {
        const Parameters p(check, node, type, {"seed"});
        const std::uint32_t seed = p.seed("seed", BushDesc{}.seed);
        // The largest of 2000 seeds measured: 712 and 1320 triangles (geometry/Plants.h).
        return {"bush seed " + std::to_string(seed), [seed] { return makeBush({.seed = seed}); },
                800};
    }
    if (type == "tree") {
        const Parameters p(check, node, type, {"seed", "leafCards"});
        const std::uint32_t seed = p.seed("seed", TreeDesc{}.seed);
        const bool cards = p.boolean("leafCards", false);
        // The label carries the option, so the renderer's coarser levels keep it (LodMeshes).
        const std::string key = "tree seed " + std::to_string(seed) + (cards ? " cards" : "");
        return {key, [seed, cards] { return makeTree({.seed = seed, .leafCards = cards}); }, 1500};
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

MeshChoice MeshReader::read(const Validator& check, const Node& node, std::string& label) {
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
        return {it->second, nullptr};
    }
    // Charged before it is built: the largest sphere is 33 million triangles.
    check.charge(node, Resource::Triangles, builtin.mostTriangles);
    geometry::MeshData data = builtin.make();
    auto mesh = std::make_shared<const geometry::MeshData>(std::move(data));
    meshes_.emplace(builtin.key, mesh);
    return {mesh, nullptr};
}

} // namespace shadelab::scene::loader
