// SPDX-License-Identifier: MIT
#pragma once
// The viewer's edits of a loaded scene, kept here (no GL) so they are tested without a window
// and the page makes them through the same functions (docs/web.md, "The viewer's controls"):
// planting a tree on a clicked point and deleting an object with everything it carries (both
// keep the flat, depth-first object list consistent: parent indices and attachedTo lights), the
// two edits of a material (docs/architecture.md, "Materials": one object's, which makes the
// material its own first, copy on write, and a shared one's, which all its users see), a
// light's place and direction, the sky's light.

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "scene/Scene.h"

namespace shadelab::scene {

// The scene's plant: a `tree` mesh of a seed drawn from `seed`, standing upright on `ground`
// (its base there, its trunk along +y), at a random size (height 1.6 to 3.2) and turn about y.
// It wears the scene's material named "plant" where there is one, else a leaf-green Lambert.
// Appended at the top level, so the objects before it keep their numbers. Returns its index.
std::size_t plantAt(Scene& scene, const glm::vec3& ground, std::uint32_t seed);

// Removes object `index` and its descendants. Lights carried by a removed object stay where
// they were last placed, no longer attached; later objects and their lights are renumbered.
void removeObject(Scene& scene, std::size_t index);

// How many objects hold material `id`.
std::size_t usersOf(const Scene& scene, MaterialId id);

// Copy on write: the id of a material that object `index` alone holds, made for it (a copy of
// the one it holds, inline) when that one is named, the default, or shared with another object.
MaterialId ownMaterial(Scene& scene, std::size_t index);

// The material object `index` alone holds (ownMaterial), to change in place.
SurfaceMaterial& ownSurface(Scene& scene, std::size_t index);

// Object `index` drawn with `material`: the parameters of its own material (ownMaterial) set;
// nothing changes, and no copy is made, when they are already its parameters.
void setObjectMaterial(Scene& scene, std::size_t index, const lighting::Material& material);

// The entry `id` (a named material, mostly) takes `material`'s parameters, for every object
// that holds it; nothing changes when they are already its parameters.
void setSharedMaterial(Scene& scene, MaterialId id, const lighting::Material& material);

// The number of objects in the subtree rooted at `index` (the object itself included): in
// depth-first order they are objects[index] to objects[index + count - 1].
std::size_t subtreeSize(const Scene& scene, std::size_t index);

// `material` with built-in model `model` and its preset (the viewer's keys 1-8 and its panel's
// model choice); a built-in model replaces a model file's.
lighting::Material withModel(const lighting::Material& material, lighting::ModelId model);

// Puts light `index` at world-space `position` (a point or spot light; an attached light keeps
// riding its object: its object-space position is changed to match). Through LightSet::set.
void moveLight(Scene& scene, double timeSeconds, std::size_t index, const glm::vec3& position);
// Points a directional or spot light along world-space `direction` (not zero), likewise.
void turnLight(Scene& scene, double timeSeconds, std::size_t index, const glm::vec3& direction);
// The sky's light: none without a sky, which is the light.
void setEnvironmentLight(Scene& scene, const EnvironmentLight& light);

} // namespace shadelab::scene
