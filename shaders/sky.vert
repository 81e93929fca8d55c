// SPDX-License-Identifier: MIT
// The sky: one triangle that covers the whole viewport, at the far plane (z = w, so depth 1),
// drawn after the objects with GL_LEQUAL, so only the pixels no object covered pay for it.

out vec2 vNdc;

void main() {
    // Vertices 0, 1, 2 give (-1, -1), (3, -1) and (-1, 3): one triangle around the viewport.
    vec2 ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
    vNdc = ndc;
    gl_Position = vec4(ndc, 1.0, 1.0);
}
