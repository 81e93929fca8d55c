// SPDX-License-Identifier: MIT
// Picking: the same positions as every surface program, transformed the same way, so the
// pick pass covers exactly the pixels the picture shows.

layout(location = ATTRIB_POSITION) in vec3 aPosition;

uniform mat4 uModelViewProjection;

void main() {
    gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
}
