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
#if defined(TEXTURED)
flat out vec3 gK;
flat out vec3 gS;
#else
flat out vec3 gColor;
#endif
#if defined(SURFACE_UVS)
out vec2 gUv; // the texture's and the maps' (SURFACE_UVS: TEXTURED or a map)
#endif
#elif defined(SHADING_GOURAUD) && defined(SHADOWS)
// Each shadow-casting light's term travels apart from the rest (shadows.glsl), unclamped, and
// so do the position and normal where the fragment looks its visibility up.
#if defined(TEXTURED)
out vec3 vK[SHADOW_PARTS];
out vec3 vS[SHADOW_PARTS];
out vec3 vBackK[SHADOW_PARTS];
out vec3 vBackS[SHADOW_PARTS];
#else
out vec3 vParts[SHADOW_PARTS];
out vec3 vBackParts[SHADOW_PARTS];
#endif
out vec3 vWorldPosition;
out vec3 vWorldNormal;
#elif defined(SHADING_GOURAUD) && defined(TEXTURED)
// The texel is known only per fragment, so the two parts of C = t (.) K + S travel unclamped.
out vec3 vK;
out vec3 vS;
out vec3 vBackK;
out vec3 vBackS;
out vec3 vWorldPosition;
out vec3 vWorldNormal;
#elif defined(SHADING_GOURAUD)
out vec3 vColor;
out vec3 vBackColor;
out vec3 vWorldPosition;
out vec3 vWorldNormal;
#else
out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec3 vWorldTangent;
#endif
#if defined(SURFACE_UVS) && !defined(FLAT_FACE_VERTICES)
out vec2 vUv;
#endif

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
#if defined(TEXTURED)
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
