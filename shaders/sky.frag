// SPDX-License-Identifier: MIT
// The sky's colour for the view direction d through each pixel (SCENE_FORMAT.md, Sky).
// SKY_GRADIENT, SKY_CUBEMAP or SKY_DOME is #defined by the composer.

in vec2 vNdc;
out vec4 fragColor;

// inverse(projection * view without its translation): the sky turns with the camera and never
// moves with it, as if it lay at infinity.
uniform mat4 uInverseViewProjection;
// The viewer's K key anchors the sky to a cube of this half-size around the world origin, seen
// from uEye, so the skybox shows as the box it is.
uniform bool uAnchored;
uniform vec3 uEye;
uniform float uBoxHalfSize;

#if defined(SKY_GRADIENT)
uniform vec3 uZenith;
uniform vec3 uHorizon;
uniform vec3 uNadir;
#elif defined(SKY_CUBEMAP)
uniform samplerCube uSkyTexture; // unit 0
#else
uniform sampler2D uSkyTexture; // unit 0, equirectangular
#endif

const float PI = 3.14159265358979323846;

// Where the ray from uEye along d leaves the box [-s, s]^3, as a direction from its centre.
vec3 anchoredDirection(vec3 d) {
    vec3 inverse = 1.0 / d;
    vec3 t0 = (-vec3(uBoxHalfSize) - uEye) * inverse;
    vec3 t1 = (vec3(uBoxHalfSize) - uEye) * inverse;
    vec3 tFar = max(t0, t1);
    vec3 tNear = min(t0, t1);
    float exitT = min(min(tFar.x, tFar.y), tFar.z);
    float entryT = max(max(tNear.x, tNear.y), tNear.z);
    if (exitT <= max(entryT, 0.0)) {
        return d; // the box is behind or beside the eye: fall back to the sky at infinity
    }
    return normalize(uEye + exitT * d);
}

void main() {
    vec4 far = uInverseViewProjection * vec4(vNdc, 1.0, 1.0);
    vec3 d = normalize(far.xyz / far.w);
    if (uAnchored) {
        d = anchoredDirection(d);
    }
#if defined(SKY_GRADIENT)
    vec3 color = d.y >= 0.0 ? uHorizon + (uZenith - uHorizon) * d.y
                            : uHorizon + (uNadir - uHorizon) * (-d.y);
#elif defined(SKY_CUBEMAP)
    vec3 color = texture(uSkyTexture, d).rgb;
#else
    // The sphere's uv mapping applied to d: u = atan2(x, z) / 2 pi in [0, 1), v = 1 - acos(y) / pi.
    float u = atan(d.x, d.z) / (2.0 * PI);
    u = u < 0.0 ? u + 1.0 : u;
    vec2 uv = vec2(u, 1.0 - acos(clamp(d.y, -1.0, 1.0)) / PI);
    // u jumps from 1 to 0 on the -z meridian, which would make the derivatives huge there and
    // pick the smallest mipmap: a seam. The same u with its jump on the +z meridian has the
    // true derivatives there, so each pixel uses the smaller of the two.
    vec2 uvShifted = vec2(fract(uv.x + 0.5), uv.y);
    vec2 dx = dFdx(uv), dy = dFdy(uv);
    vec2 dxShifted = dFdx(uvShifted), dyShifted = dFdy(uvShifted);
    if (dot(dxShifted, dxShifted) + dot(dyShifted, dyShifted) < dot(dx, dx) + dot(dy, dy)) {
        dx = dxShifted;
        dy = dyShifted;
    }
    vec3 color = textureGrad(uSkyTexture, uv, dx, dy).rgb;
#endif
    fragColor = vec4(encodeOutput(clamp(color, 0.0, 1.0)), 1.0);
}
