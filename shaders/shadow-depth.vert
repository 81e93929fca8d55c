// SPDX-License-Identifier: MIT
// The shadow pass: every shadow-casting object's triangles into one layer of the depth map,
// from the light's view. Only depth is written. With SHADOW_MASK (a caster whose alphaMode is
// mask, docs/lighting.md "Transparency") the texture's uvs go on to the fragment stage.

layout(location = ATTRIB_POSITION) in vec3 aPosition;
#if defined(SHADOW_MASK)
layout(location = ATTRIB_UV) in vec2 aUv;
uniform vec2 uUvScale;
out vec2 vUv;
#endif

uniform mat4 uLightMatrix; // the layer's projection * view * the object's model matrix

void main() {
#if defined(SHADOW_MASK)
    vUv = aUv * uUvScale;
#endif
    gl_Position = uLightMatrix * vec4(aPosition, 1.0);
}
