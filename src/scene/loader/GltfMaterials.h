// SPDX-License-Identifier: MIT
#pragma once
// A glTF model's metallic-roughness materials as shadelab materials: Cook-Torrance with the GGX
// distribution, by the rules of docs/lighting.md ("glTF materials"): rd = baseColor (1 -
// metallic), f0 = mix(0.04, baseColor, metallic), rs = 1, roughness m = r^2 (glTF's alpha);
// the base colour texture is the texture, and the normal, occlusion, emissive and
// metallic-roughness textures become maps. Images are decoded by the TextureReader (our own
// decoders), charged to the texel budget from their headers.

#include <functional>
#include <string>
#include <vector>

#include "scene/Scene.h"
#include "scene/loader/MeshReader.h"
#include "scene/loader/TextureReader.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

// One SurfaceMaterial per material of the file, in its order; `base` (the object's material or
// the default) gives what glTF does not (ra, the shading mode). Errors at `fileNode`; what is
// drawn otherwise than the file asks is said once through `warnOnce`.
std::vector<SurfaceMaterial>
readGltfMaterials(const Validator& check, const Node& fileNode, const FileModel& model,
                  const SurfaceMaterial& base, TextureReader& textures,
                  const std::function<void(const std::string&)>& warnOnce);

} // namespace shadelab::scene::loader
