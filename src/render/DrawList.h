// SPDX-License-Identifier: MIT
#pragma once
// One frame's draws in the order that costs least: in groups of one program, material (its id
// in the scene's table: few buffer binds) and texture, the groups and the draws in each front
// to back, so the depth test rejects hidden fragments before they are shaded; equal distances
// by mesh.

#include <cstddef>
#include <vector>

#include "gl/Texture.h"
#include "render/GpuMesh.h"
#include "render/LightingProgram.h"
#include "scene/Scene.h"

namespace shadelab::render {

struct DrawItem {
    LightingProgram* program = nullptr;
    scene::MaterialId material = 0;       // the object's entry of Scene::materials
    const gl::Texture* texture = nullptr; // textured programs only
    const GpuMesh* mesh = nullptr;        // the level of detail chosen
    float distance = 0.0f;                // from the eye to the bounding sphere's centre
    float farDistance = 0.0f;   // from the eye to the sphere's far side: distance + radius
    bool cullBackFaces = false; // a closed solid seen from outside
    std::size_t object = 0;     // index into Scene::objects
};

void sortDrawItems(std::vector<DrawItem>& items);

// Whether two sorted draws can be one instanced draw: the same program, material (so the same
// texture, uv scale and maps), mesh and back-face choice; only the matrices differ.
bool drawTogether(const DrawItem& a, const DrawItem& b);

// The program variant that reads its matrices per instance (surface.vert's INSTANCED).
inline ShaderVariant instancedVariant(bool textured) {
    ShaderVariant variant;
    variant.textured = textured;
    variant.instanced = true;
    return variant;
}

} // namespace shadelab::render
