// SPDX-License-Identifier: MIT
#pragma once
// One frame's draws in the order that costs least: in groups of one program, material and
// texture (few glUseProgram and uploads; LightingProgram skips an equal one), the groups and
// the draws in each front to back, so the depth test rejects hidden fragments before they are
// shaded; equal distances by mesh.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "gl/Texture.h"
#include "lighting/Material.h"
#include "render/GpuMesh.h"
#include "render/LightingProgram.h"
#include "scene/Scene.h"

namespace shadelab::render {

struct DrawItem {
    LightingProgram* program = nullptr;
    int material = 0;                     // MaterialIds: equal materials, equal ids
    const gl::Texture* texture = nullptr; // textured programs only
    const GpuMesh* mesh = nullptr;        // the level of detail chosen
    float distance = 0.0f;                // from the eye to the bounding sphere's centre
    float farDistance = 0.0f;   // from the eye to the sphere's far side: distance + radius
    bool cullBackFaces = false; // a closed solid seen from outside
    std::size_t object = 0;     // index into Scene::objects
};

void sortDrawItems(std::vector<DrawItem>& items);

// Whether two sorted draws can be one instanced draw: the same program, material, texture
// (with the same uv scale), mesh and back-face choice; only the matrices differ.
bool drawTogether(const DrawItem& a, const DrawItem& b, const std::vector<scene::Object>& objects);

// The program variant that reads its matrices per instance (surface.vert's INSTANCED).
inline ShaderVariant instancedVariant(bool textured) {
    ShaderVariant variant;
    variant.textured = textured;
    variant.instanced = true;
    return variant;
}

// Numbers the distinct materials of one frame: a sort key that equal materials share.
class MaterialIds {
public:
    int of(const lighting::Material& material);

private:
    // The packed MaterialBlock, model and shading: everything that reaches the shader.
    using Key = std::string;
    std::map<Key, int> ids_;
};

} // namespace shadelab::render
