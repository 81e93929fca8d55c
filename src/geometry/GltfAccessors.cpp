// SPDX-License-Identifier: MIT
// Reading a glTF primitive's accessors (see GltfAccessors.h). tinygltf parses the JSON and
// loads the buffers, but checks neither a buffer view against its buffer nor an accessor
// against its view: every such range is checked here, in 64-bit arithmetic, before a read.

#include "geometry/GltfAccessors.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <glm/geometric.hpp>

#include "geometry/GltfModel.h"
#include "geometry/Meshes.h"

namespace shadelab::geometry::gltf {
namespace {

// An accessor's elements, checked: element i, component c is at data + i * stride + c * size.
struct View {
    const std::uint8_t* data = nullptr; // null: a view-less accessor, all zeros (the spec's rule)
    std::size_t count = 0, stride = 0, componentSize = 0;
    int componentType = 0, components = 0;
    bool normalized = false;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    throw GltfError(where + ": " + what);
}

int componentsOf(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
        return 4;
    default:
        return 0; // matrices are never vertex attributes we read
    }
}

std::size_t sizeOf(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

View viewOf(const tinygltf::Model& model, int index, const std::string& where) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
        fail(where, "accessor " + std::to_string(index) + " does not exist (the file has " +
                        std::to_string(model.accessors.size()) + "); fix the index");
    }
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    const std::string at = where + ", accessors[" + std::to_string(index) + "]";
    View view;
    view.count = a.count;
    view.componentType = a.componentType;
    view.components = componentsOf(a.type);
    view.componentSize = sizeOf(a.componentType);
    view.normalized = a.normalized;
    if (view.components == 0 || view.componentSize == 0) {
        fail(at, "has a type or componentType that no vertex attribute uses; fix the accessor");
    }
    if (a.sparse.isSparse) {
        fail(at, "is sparse, which shadelab does not read; export without sparse accessors");
    }
    if (a.count == 0) {
        fail(at, "has count 0; a primitive needs at least one element");
    }
    const std::uint64_t element = view.componentSize * static_cast<std::uint64_t>(view.components);
    if (a.bufferView < 0) {
        view.stride = element; // no data: zeros
        return view;
    }
    if (static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size()) {
        fail(at, "names bufferView " + std::to_string(a.bufferView) + ", which does not exist");
    }
    const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size()) {
        fail(at,
             "lies in a bufferView whose buffer " + std::to_string(bv.buffer) + " does not exist");
    }
    const std::vector<unsigned char>& buffer =
        model.buffers[static_cast<std::size_t>(bv.buffer)].data;
    const std::uint64_t viewEnd = static_cast<std::uint64_t>(bv.byteOffset) + bv.byteLength;
    if (bv.byteOffset > buffer.size() || viewEnd > buffer.size()) {
        fail(at, "lies in bufferViews[" + std::to_string(a.bufferView) + "], which ends at byte " +
                     std::to_string(viewEnd) + " of a buffer of " + std::to_string(buffer.size()) +
                     "; fix its byteOffset and byteLength");
    }
    const std::uint64_t stride = bv.byteStride == 0 ? element : bv.byteStride;
    if (stride < element || stride % view.componentSize != 0 || stride > 252) {
        fail(at, "has a byteStride of " + std::to_string(bv.byteStride) +
                     ", which does not fit its elements; fix the bufferView's byteStride");
    }
    // The last element's end, in 64 bits: count * stride cannot wrap for count < 2^56.
    const std::uint64_t end = static_cast<std::uint64_t>(a.byteOffset) +
                              (static_cast<std::uint64_t>(a.count) - 1) * stride + element;
    if (static_cast<std::uint64_t>(a.count) > (std::uint64_t{1} << 40) || end > bv.byteLength) {
        fail(at, "reads " + std::to_string(a.count) + " elements past the end of its bufferView (" +
                     std::to_string(bv.byteLength) + " bytes); fix its count or byteOffset");
    }
    view.data = buffer.data() + bv.byteOffset + a.byteOffset;
    view.stride = stride;
    return view;
}

double component(const View& v, std::size_t i, int c) {
    if (v.data == nullptr) {
        return 0.0;
    }
    const std::uint8_t* p = v.data + i * v.stride + static_cast<std::size_t>(c) * v.componentSize;
    switch (v.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, sizeof f);
        return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return v.normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const auto s = static_cast<std::int8_t>(*p);
        return v.normalized ? std::max(s / 127.0, -1.0) : s;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t u;
        std::memcpy(&u, p, sizeof u);
        return v.normalized ? u / 65535.0 : u;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t s;
        std::memcpy(&s, p, sizeof s);
        return v.normalized ? std::max(s / 32767.0, -1.0) : s;
    }
    default: {
        std::uint32_t u;
        std::memcpy(&u, p, sizeof u);
        return u;
    }
    }
}

int attribute(const tinygltf::Primitive& p, const char* name) {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
}

View checkedView(const tinygltf::Model& model, int index, const std::string& where,
                 const char* name, int components, bool floatOnly) {
    const View v = viewOf(model, index, where + ", " + name);
    if (v.components != components ||
        (floatOnly && v.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)) {
        fail(where + ", " + name, std::string("must be ") + (components == 1 ? "SCALAR" : "VEC") +
                                      (components == 1 ? "" : std::to_string(components)) +
                                      (floatOnly ? " of FLOAT" : "") + "; fix the accessor");
    }
    return v;
}

View positionsOf(const tinygltf::Model& model, const tinygltf::Primitive& p,
                 const std::string& where) {
    const int index = attribute(p, "POSITION");
    if (index < 0) {
        fail(where, "has no POSITION attribute; every primitive needs one");
    }
    return checkedView(model, index, where, "POSITION", 3, true);
}

// The vertex index of each corner, as listed (triangles, a strip or a fan), each checked.
std::vector<std::uint32_t> cornersOf(const tinygltf::Model& model, const tinygltf::Primitive& p,
                                     std::size_t vertexCount, const std::string& where) {
    std::vector<std::uint32_t> listed;
    if (p.indices < 0) {
        listed.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) {
            listed[i] = static_cast<std::uint32_t>(i);
        }
    } else {
        const View v = checkedView(model, p.indices, where, "indices", 1, false);
        if (v.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            v.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            v.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            fail(where + ", indices", "must be unsigned integers; fix the accessor");
        }
        listed.resize(v.count);
        for (std::size_t i = 0; i < v.count; ++i) {
            const double index = component(v, i, 0);
            if (index >= static_cast<double>(vertexCount)) {
                fail(where + ", indices", "index " + std::to_string(i) + " is " +
                                              std::to_string(static_cast<std::uint64_t>(index)) +
                                              ", past the " + std::to_string(vertexCount) +
                                              " vertices; fix the index buffer");
            }
            listed[i] = static_cast<std::uint32_t>(index);
        }
    }
    if (p.mode == TINYGLTF_MODE_TRIANGLES || p.mode == -1) {
        listed.resize(listed.size() / 3 * 3);
        return listed;
    }
    std::vector<std::uint32_t> corners;
    for (std::size_t i = 2; i < listed.size(); ++i) {
        if (p.mode == TINYGLTF_MODE_TRIANGLE_FAN) {
            corners.insert(corners.end(), {listed[0], listed[i - 1], listed[i]});
        } else if (i % 2 == 0) {
            corners.insert(corners.end(), {listed[i - 2], listed[i - 1], listed[i]});
        } else {
            corners.insert(corners.end(), {listed[i - 1], listed[i - 2], listed[i]});
        }
    }
    return corners;
}

bool drawsTriangles(const tinygltf::Primitive& p) {
    return p.mode == -1 || p.mode == TINYGLTF_MODE_TRIANGLES ||
           p.mode == TINYGLTF_MODE_TRIANGLE_STRIP || p.mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

} // namespace

std::uint64_t primitiveCost(const tinygltf::Model& model, const tinygltf::Primitive& p,
                            const std::string& where) {
    if (!drawsTriangles(p)) {
        return 0;
    }
    const View positions = positionsOf(model, p, where);
    std::uint64_t listed = positions.count;
    if (p.indices >= 0) {
        listed = checkedView(model, p.indices, where, "indices", 1, false).count;
    }
    const std::uint64_t triangles = p.mode == -1 || p.mode == TINYGLTF_MODE_TRIANGLES
                                        ? listed / 3
                                        : (listed > 2 ? listed - 2 : 0);
    return std::max<std::uint64_t>(triangles, (positions.count + 2) / 3);
}

MeshData readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& p,
                       const std::string& where) {
    const View positions = positionsOf(model, p, where);
    const std::vector<std::uint32_t> corners = cornersOf(model, p, positions.count, where);
    MeshData mesh;
    mesh.vertices.resize(positions.count);
    for (std::size_t i = 0; i < positions.count; ++i) {
        glm::vec3& position = mesh.vertices[i].position;
        for (int c = 0; c < 3; ++c) {
            position[c] = static_cast<float>(component(positions, i, c));
        }
        if (!std::isfinite(position.x) || !std::isfinite(position.y) ||
            !std::isfinite(position.z)) {
            fail(where + ", POSITION",
                 "vertex " + std::to_string(i) + " is not finite; fix the exporter's output");
        }
    }
    const int uvIndex = attribute(p, "TEXCOORD_0");
    if (uvIndex >= 0) {
        const View uvs = checkedView(model, uvIndex, where, "TEXCOORD_0", 2, false);
        for (std::size_t i = 0; i < std::min(uvs.count, mesh.vertices.size()); ++i) {
            // glTF's uv (0, 0) is the image's top-left corner, shadelab's its bottom-left.
            mesh.vertices[i].uv = {component(uvs, i, 0), 1.0 - component(uvs, i, 1)};
        }
    }
    const int normalIndex = attribute(p, "NORMAL");
    if (normalIndex >= 0) {
        const View normals = checkedView(model, normalIndex, where, "NORMAL", 3, false);
        for (std::size_t i = 0; i < std::min(normals.count, mesh.vertices.size()); ++i) {
            const glm::vec3 n(component(normals, i, 0), component(normals, i, 1),
                              component(normals, i, 2));
            const float length = glm::length(n);
            if (std::isfinite(length) && length > 1e-12f) {
                mesh.vertices[i].normal = n / length;
            }
        }
        mesh.indices = corners;
    } else {
        // The specification's rule: no normals, flat shading; so every corner is its own vertex.
        MeshData flat;
        for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
            Vertex a = mesh.vertices[corners[t]], b = mesh.vertices[corners[t + 1]],
                   c = mesh.vertices[corners[t + 2]];
            const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
            const float length = glm::length(n);
            a.normal = b.normal = c.normal = length > 0.0f ? n / length : glm::vec3(0, 1, 0);
            for (const Vertex& v : {a, b, c}) {
                flat.indices.push_back(static_cast<std::uint32_t>(flat.vertices.size()));
                flat.vertices.push_back(v);
            }
        }
        mesh = std::move(flat);
    }
    const int tangentIndex = attribute(p, "TANGENT");
    if (tangentIndex >= 0 && normalIndex >= 0) {
        const View tangents = checkedView(model, tangentIndex, where, "TANGENT", 4, true);
        // Only the direction is kept: the sign w (mirrored uvs) is what the shaders take from
        // the uvs' screen-space derivatives (docs/lighting.md, "Maps"), so it needs no carrying.
        for (std::size_t i = 0; i < std::min(tangents.count, mesh.vertices.size()); ++i) {
            Vertex& v = mesh.vertices[i];
            const glm::vec3 t(component(tangents, i, 0), component(tangents, i, 1),
                              component(tangents, i, 2));
            const glm::vec3 orthogonal = t - v.normal * glm::dot(v.normal, t);
            const float length = glm::length(orthogonal);
            v.tangent = std::isfinite(length) && length > 1e-6f ? orthogonal / length
                                                                : fallbackTangent(v.normal);
        }
    } else if (uvIndex >= 0) {
        computeTangentsFromUvs(mesh);
    } else {
        for (Vertex& v : mesh.vertices) {
            v.tangent = fallbackTangent(v.normal);
        }
    }
    return mesh;
}

} // namespace shadelab::geometry::gltf
