// SPDX-License-Identifier: MIT
// The vertex stage of every shading mode. Positions, normals and tangents go to world space;
// in Gouraud mode the lighting is evaluated here, once per vertex.

layout(location = ATTRIB_POSITION) in vec3 aPosition;
layout(location = ATTRIB_NORMAL) in vec3 aNormal;
layout(location = ATTRIB_TANGENT) in vec3 aTangent;
layout(location = ATTRIB_UV) in vec2 aUv;

#if defined(INSTANCED)
// One draw for many objects of one mesh and material: each instance brings its own matrices.
layout(location = ATTRIB_INSTANCE_MODEL) in mat4 aModel;
layout(location = ATTRIB_INSTANCE_NORMAL_MATRIX) in mat3 aNormalMatrix;
#define MODEL_MATRIX aModel
#define NORMAL_MATRIX aNormalMatrix
#else
uniform mat4 uModel;
uniform mat3 uNormalMatrix; // transpose(inverse(mat3(uModel))), computed on the CPU
#define MODEL_MATRIX uModel
#define NORMAL_MATRIX uNormalMatrix
#endif
// uView and uProjection: the Camera block of lighting.glsl.

#if defined(FLAT_FACE_VERTICES)
// Flat shading without a geometry stage (WebGL2): each vertex carries its face's normal, mean
// tangent and centroid (render/FacedMesh.h), and does what flat.geom does for the face.
layout(location = ATTRIB_FACE_CENTRE) in vec3 aFaceCentre;
#endif
// The outs (into flat.geom or into the fragment stage) are declared above this file by the
// composer, from the one table of them (render/StageInterface.cpp).

void main() {
    vec4 world = MODEL_MATRIX * vec4(aPosition, 1.0);
    // w = 0 for directions would still be wrong under non-uniform scale; the normal matrix
    // keeps normals perpendicular to the surface.
#if defined(TEACHING_NORMALS_BY_MODEL_MATRIX_W1)
    // Teaching path (b), the mistake: w = 1 lets translation into the normal, and mat3(M)
    // tilts it under non-uniform scale.
    vec3 normal = normalize((MODEL_MATRIX * vec4(aNormal, 1.0)).xyz);
#else
    vec3 normal = normalize(NORMAL_MATRIX * aNormal);
#endif
    vec3 tangent = mat3(MODEL_MATRIX) * aTangent;
    gl_Position = uProjection * uView * world;
#if defined(FLAT_FACE_VERTICES)
    vec3 centre = (MODEL_MATRIX * vec4(aFaceCentre, 1.0)).xyz;
#if !defined(TEACHING_ONE_SIDED)
    normal = dot(normal, uEye - centre) < 0.0 ? -normal : normal; // the back, as flat.geom
#endif
#if defined(SURFACE_UVS)
    gUv = aUv * uUvScale;
#endif
#if defined(SHADOWS)
    // As flat.geom: the face's parts, and where each fragment looks its visibility up.
    gWorldPosition = world.xyz;
    gFaceNormal = normal;
#if defined(TEXTURED)
    shadeAffineParts(centre, normal, tangent, gK, gS);
#else
    shadeParts(centre, normal, tangent, gParts);
#endif
#elif defined(TEXTURED)
    shadeAffine(centre, normal, tangent, gK, gS);
#else
    gColor = shade(centre, normal, tangent);
#endif
#else
#if defined(SURFACE_UVS)
    vUv = aUv * uUvScale;
#endif
#endif
// Gouraud lights both sides (docs/lighting.md, "Back faces"): only the fragment knows which
// side it shows, from vWorldPosition and vWorldNormal.
#if defined(FLAT_FACE_VERTICES)
#elif defined(SHADING_GOURAUD) && defined(SHADOWS)
#if defined(TEXTURED)
    shadeAffineParts(world.xyz, normal, tangent, vK, vS);
    shadeAffineParts(world.xyz, -normal, tangent, vBackK, vBackS);
#else
    shadeParts(world.xyz, normal, tangent, vParts);
    shadeParts(world.xyz, -normal, tangent, vBackParts);
#endif
#elif defined(SHADING_GOURAUD) && defined(TEXTURED)
    shadeAffine(world.xyz, normal, tangent, vK, vS);
    shadeAffine(world.xyz, -normal, tangent, vBackK, vBackS);
#elif defined(SHADING_GOURAUD)
    vColor = shade(world.xyz, normal, tangent);
    vBackColor = shade(world.xyz, -normal, tangent);
#endif
#if !defined(FLAT_FACE_VERTICES)
    vWorldPosition = world.xyz;
    vWorldNormal = normal;
#endif
#if !defined(FLAT_FACE_VERTICES) && !defined(SHADING_GOURAUD)
    vWorldTangent = tangent;
#endif
}
