// SPDX-License-Identifier: MIT
// Flat shading: one evaluation per triangle, at its centroid, with the geometric face normal,
// turned to agree with the vertex normals (so a mirroring transform cannot turn it inside out),
// and then to the eye's side if the eye sees its back.

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

// The ins (each vertex's world-space frame and uvs) and the outs (the face's colour, or its K
// and S, or its parts with SHADOWS) are declared above this file by the composer, from the one
// table of them (render/StageInterface.cpp).

void main() {
    vec3 p0 = vWorldPosition[0], p1 = vWorldPosition[1], p2 = vWorldPosition[2];
    vec3 faceNormal = normalize(cross(p1 - p0, p2 - p0));
    if (dot(faceNormal, vWorldNormal[0] + vWorldNormal[1] + vWorldNormal[2]) < 0.0) {
        faceNormal = -faceNormal;
    }
    vec3 center = (p0 + p1 + p2) / 3.0;
    // Seen from its back, the face is lit with its normal flipped (docs/lighting.md, "Back
    // faces"), as the fragment stage of the other modes does; not in the pitfalls.
#if !defined(TEACHING_ONE_SIDED)
    if (dot(faceNormal, uEye - center) < 0.0) {
        faceNormal = -faceNormal;
    }
#endif
    vec3 tangent = (vWorldTangent[0] + vWorldTangent[1] + vWorldTangent[2]) / 3.0;
#if defined(SHADOWS) && defined(TEXTURED)
    vec3 K[SHADOW_PARTS], S[SHADOW_PARTS];
    shadeAffineParts(center, faceNormal, tangent, K, S);
#elif defined(SHADOWS)
    vec3 parts[SHADOW_PARTS];
    shadeParts(center, faceNormal, tangent, parts);
#elif defined(TEXTURED)
    vec3 K, S;
    shadeAffine(center, faceNormal, tangent, K, S);
#else
    vec3 color = shade(center, faceNormal, tangent);
#endif
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
#if defined(SHADOWS)
        gWorldPosition = vWorldPosition[i];
        gFaceNormal = faceNormal;
#if defined(TEXTURED)
        gK = K;
        gS = S;
#else
        gParts = parts;
#endif
#elif defined(TEXTURED)
        gK = K;
        gS = S;
#else
        gColor = color;
#endif
#if defined(SURFACE_UVS)
        gUv = vUv[i];
#endif
        EmitVertex();
    }
    EndPrimitive();
}
