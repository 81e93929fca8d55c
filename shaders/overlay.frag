// SPDX-License-Identifier: MIT
// The viewer's overlay (the selected object's outline, a Bezier curve and its control
// polygon): one flat colour, unlit, so it reads the same in every scene. Drawn through
// pick.vert, which places vertices exactly where the surface programs do.

uniform vec3 uColor;

layout(location = 0) out vec4 fragColor;

void main() {
    fragColor = vec4(uColor, 1.0);
}
