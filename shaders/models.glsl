// SPDX-License-Identifier: MIT
// The lighting models of LIGHTING.md, one function each: c(L) and the ambient term A.
// Each mirrors the C++ function of the same name in src/lighting/Models.cpp; the registry
// (src/lighting/Registry.cpp) names them, and the composer calls the chosen one through
// the REFLECT and AMBIENT #defines.

// MaterialParams, the material's parameters, is declared before this file by the composer,
// from the parameter table (src/render/MaterialBlock.cpp): one field per row, named by its key.

// ---- Term views (docs/lighting.md, "Term views"): the composer #defines TERM_VIEW and one
// TERM_<PART> for a picture of one part of C. Each model marks its diffuse and specular parts
// with these; a part not drawn is replaced by 0, not multiplied by it, so it cannot bring a NaN
// into the part drawn. Without TERM_VIEW they change nothing. Twins: lighting/Models.cpp.
#if defined(TERM_VIEW) && !defined(TERM_DIFFUSE)
#define DIFFUSE_PART(c) vec3(0.0)
#else
#define DIFFUSE_PART(c) (c)
#endif
#if defined(TERM_VIEW) && !defined(TERM_SPECULAR)
#define SPECULAR_PART(c) vec3(0.0)
#else
#define SPECULAR_PART(c) (c)
#endif
#if defined(TERM_VIEW) && !defined(TERM_AMBIENT)
#define AMBIENT_PART(c) vec3(0.0)
#else
#define AMBIENT_PART(c) (c)
#endif
#if defined(TERM_VIEW) && !defined(TERM_EMISSIVE)
#define EMISSIVE_PART(c) vec3(0.0)
#else
#define EMISSIVE_PART(c) (c)
#endif
// ---- end of the term views section ----

// Unit vectors in world space at the shaded point.
struct Frame {
    vec3 N;
    vec3 T;
    vec3 B;
    vec3 V;
    vec3 L;
};

const float PI = 3.14159265358979323846;

// A dot product of float unit vectors resolves about 1e-7, so a cosine below this cannot be told
// from 0. Denominators that hold a cosine are floored here: at grazing angles the microfacet and
// Ward terms diverge, and a float product of two small cosines underflows to 0. Above the floor
// the formulas are exactly those of LIGHTING.md.
const float MIN_COSINE = 1e-6;
// Cook-Torrance m and Ward's alphas are divisors (squared, or multiplied together); below this
// 1/m^2 and 1/(ax*ay) leave float's range. A highlight this narrow is below pixel size anyway.
const float MIN_ROUGHNESS = 1e-3;
// Squared length of L + V below which H is taken to be N (see halfVector).
const float MIN_HALF_LENGTH2 = 1e-24;

// Strauss' constants (LIGHTING.md).
const float STRAUSS_KF = 1.12;
const float STRAUSS_KG = 1.01;
const float STRAUSS_KJ = 0.1;

// pow() is undefined in GLSL for a zero base; a cosine of 0 gives no highlight at any h.
float guardedPow(float base, float exponent) {
    return base > 0.0 ? pow(base, exponent) : 0.0;
}

#if defined(TEACHING_NO_FACING_GUARD)
// Teaching path (d), the mistake: every point counts as lit, so specular terms reach surfaces
// that face away from the light. Only `shadelab pitfalls` compiles this.
bool isLit(Frame f) { return true; }
#else
bool isLit(Frame f) { return dot(f.N, f.L) > 0.0; }
#endif
bool isSeen(Frame f) { return dot(f.N, f.V) > 0.0; }
// Rounding can put a dot product of unit vectors just outside [-1, 1]; pow and acos of such a
// value are undefined, and the negative half is excluded by the lit/seen guards anyway.
float clampCosine(float c) { return clamp(c, 0.0, 1.0); }
float floorCosine(float c) { return max(c, MIN_COSINE); }
// Multiplication rather than pow(): GLSL pow() is undefined for a zero base.
float pow5(float x) {
    float x2 = x * x;
    return x2 * x2 * x;
}
// Schlick's Fresnel, shared by Cook-Torrance and Ashikhmin-Shirley. The cosine is V.H, which
// equals L.H: using N.V here is the pitfall LIGHTING.md names.
vec3 schlick(vec3 r0, float cosine) { return r0 + (1.0 - r0) * pow5(1.0 - cosine); }

// normalize(L + V), or N where L + V all but vanishes, whose direction is then undefined and whose
// normalisation would be 0/0 (or NaN after underflow). Blinn, guarded by lit alone, meets it at
// V = -L. |L + V| >= N.L + N.V, so under the lit and seen guards it happens only where both
// cosines are below 1e-12, far inside the cosine floor.
vec3 halfVector(Frame f) {
    vec3 v = f.L + f.V;
    float length2 = dot(v, v);
    return length2 > MIN_HALF_LENGTH2 ? v * inversesqrt(length2) : f.N;
}

// F and G of Strauss. x is a normalised angle in [0, 1]; x - k never vanishes there because
// both constants exceed 1.
float straussFresnel(float x) {
    float kf = STRAUSS_KF;
    return (1.0 / ((x - kf) * (x - kf)) - 1.0 / (kf * kf)) /
           (1.0 / ((1.0 - kf) * (1.0 - kf)) - 1.0 / (kf * kf));
}
float straussShadow(float x) {
    float kg = STRAUSS_KG;
    return (1.0 / ((1.0 - kg) * (1.0 - kg)) - 1.0 / ((x - kg) * (x - kg))) /
           (1.0 / ((1.0 - kg) * (1.0 - kg)) - 1.0 / (kg * kg));
}
// acos(cosine) / (pi/2), clamped to [0, 1] as LIGHTING.md says; a negative cosine gives 1.
float normalisedAngle(float cosine) {
    return clamp(acos(clampCosine(cosine)) / (0.5 * PI), 0.0, 1.0);
}

vec3 ambientStandard(MaterialParams m, vec3 Ia) { return Ia * m.ra; }
vec3 ambientNone(MaterialParams m, vec3 Ia) { return vec3(0.0); }
vec3 ambientStrauss(MaterialParams m, vec3 Ia) {
    float s = min(m.smoothness, 0.999);
    return Ia * m.rd * (1.0 - s * s * s) * (1.0 - m.transparency);
}

vec3 reflectConstant(MaterialParams m, Frame f) { return m.rd; }

vec3 reflectLambert(MaterialParams m, Frame f) { return DIFFUSE_PART(m.rd * max(dot(f.N, f.L), 0.0)); }

vec3 reflectPhong(MaterialParams m, Frame f) {
    float nDotL = dot(f.N, f.L);
    vec3 c = DIFFUSE_PART(m.rd * max(nDotL, 0.0));
    if (isLit(f)) {
        vec3 R = 2.0 * nDotL * f.N - f.L;
        c += SPECULAR_PART(m.rs * guardedPow(clamp(dot(R, f.V), 0.0, 1.0), m.h));
    }
    return c;
}

vec3 reflectBlinn(MaterialParams m, Frame f) {
    vec3 c = DIFFUSE_PART(m.rd * max(dot(f.N, f.L), 0.0));
    if (isLit(f)) {
        vec3 H = halfVector(f);
        c += SPECULAR_PART(m.rs * guardedPow(clamp(dot(f.N, H), 0.0, 1.0), m.h));
    }
    return c;
}

vec3 reflectCookTorrance(MaterialParams m, Frame f) {
    float nDotL = dot(f.N, f.L);
    vec3 c = DIFFUSE_PART(m.rd * max(nDotL, 0.0));
    if (!(isLit(f) && isSeen(f))) {
        return c;
    }
    vec3 H = halfVector(f);
    float nl = clampCosine(nDotL);
    float nv = clampCosine(dot(f.N, f.V));
    float nh = floorCosine(clampCosine(dot(f.N, H)));
    float vh = floorCosine(clampCosine(dot(f.V, H)));
    float rough = max(m.roughness, MIN_ROUGHNESS);
    float m2 = rough * rough;
    float nh2 = nh * nh;
    float D = 0.0;
    if (m.distribution == 1) {
        // (N.H)^2 (a^2 - 1) + 1 regrouped as a sum of two non-negative terms: no cancellation
        // between the 1 and a large (N.H)^2 in float when a is small.
        float k = (1.0 - nh2) + nh2 * m2;
        D = m2 / (PI * k * k);
    } else {
        float tan2 = (1.0 - nh2) / nh2;
        D = exp(-tan2 / m2) / (PI * m2 * nh2 * nh2);
    }
    float G = min(1.0, min(2.0 * nh * nv / vh, 2.0 * nh * nl / vh));
    vec3 F = schlick(m.f0, vh);
    // pi F D G / (4 N.V) is written as N.L * pi F D G / (4 N.L N.V) with both cosines floored:
    // equal above the floor, finite below it, and c / (N.L) stays symmetric in L and V there too.
    c += SPECULAR_PART(m.rs * F * (PI * D * G * nl / (4.0 * floorCosine(nl) * floorCosine(nv))));
    return c;
}

// Decision: the specular term has only the [lit] guard that LIGHTING.md writes, no [seen]. For
// an unseen V, gamma clamps to 1 and G(1) = 0, so j = 0 but rn may still give a highlight, as the
// formula says. Smoothness is clamped only from above (as ambientStrauss does); the colour C is rd.
vec3 reflectStrauss(MaterialParams m, Frame f) {
    float s = min(m.smoothness, 0.999);
    float metal = m.metalness;
    float t = m.transparency;
    float nDotL = dot(f.N, f.L);
    float rdS = (1.0 - s * s * s) * (1.0 - t);
    float diffuseScale = 1.0 - metal * s;
    float hs = 3.0 / (1.0 - s);
    float rn = (1.0 - t) - rdS;
    vec3 color = m.rd;
    vec3 c = DIFFUSE_PART(color * (max(nDotL, 0.0) * diffuseScale * rdS));
    if (!isLit(f)) {
        return c;
    }
    // Angles, not cosines: feeding N.L to F and G is the pitfall LIGHTING.md names.
    float alpha = normalisedAngle(nDotL);
    float gamma = normalisedAngle(dot(f.N, f.V));
    float fAlpha = straussFresnel(alpha);
    float j = fAlpha * straussShadow(alpha) * straussShadow(gamma);
    float rj = min(1.0, rn + (rn + STRAUSS_KJ) * j);
    vec3 specularColor = 1.0 + metal * (1.0 - fAlpha) * (color - 1.0);
    vec3 R = 2.0 * nDotL * f.N - f.L;
    c += SPECULAR_PART(specularColor * (guardedPow(clampCosine(dot(R, f.V)), hs) * rj));
    return c;
}

vec3 reflectWard(MaterialParams m, Frame f) {
    float nDotL = dot(f.N, f.L);
    vec3 c = DIFFUSE_PART(m.rd * max(nDotL, 0.0));
    if (!(isLit(f) && isSeen(f))) {
        return c;
    }
    // H normalised: an unnormalised L + V inside the dot products is the pitfall LIGHTING.md names.
    vec3 H = halfVector(f);
    float nl = clampCosine(nDotL);
    float nv = clampCosine(dot(f.N, f.V));
    float nh = floorCosine(clampCosine(dot(f.N, H)));
    float ax = max(m.alphaX, MIN_ROUGHNESS);
    float ay = max(m.alphaY, MIN_ROUGHNESS);
    // The exponent as LIGHTING.md writes it, not as tan^2 from 1 - (N.H)^2, which cancels in
    // float near the highlight. A huge argument only sends exp() to 0.
    float hx = dot(H, f.T) / ax;
    float hy = dot(H, f.B) / ay;
    float lobe = exp(-(hx * hx + hy * hy) / (nh * nh));
    // Floored cosines under the root: the product of two small float cosines would underflow.
    c += SPECULAR_PART(m.rs * (lobe * nl / (4.0 * ax * ay * sqrt(floorCosine(nl) * floorCosine(nv)))));
    return c;
}

// Decision: the diffuse term rho_d is under the same [lit and seen] guard as rho_s, as the table
// row writes it. nu and nv are clamped to >= 0 so the normalisation's square root stays real.
vec3 reflectAshikhminShirley(MaterialParams m, Frame f) {
    if (!(isLit(f) && isSeen(f))) {
        return vec3(0.0);
    }
    vec3 H = halfVector(f);
    float nl = clampCosine(dot(f.N, f.L));
    float nv = clampCosine(dot(f.N, f.V));
    float nh = clampCosine(dot(f.N, H));
    float vh = floorCosine(clampCosine(dot(f.V, H)));
    float expU = max(m.nu, 0.0);
    float expV = max(m.nv, 0.0);
    float ht = dot(H, f.T);
    float hb = dot(H, f.B);
    // Decision: 1 - (N.H)^2 is computed as (H.T)^2 + (H.B)^2, its value in an orthonormal frame.
    // 1 - (N.H)^2 cancels in float near H = N and can reach 0 while the numerator does not,
    // giving an infinite exponent; this form keeps the exponent a weighted mean of nu and nv.
    // At H = N exactly the base is 1 and any exponent gives 1; the mean is used.
    float sin2 = ht * ht + hb * hb;
    float exponent = sin2 > 0.0 ? (expU * ht * ht + expV * hb * hb) / sin2 : 0.5 * (expU + expV);
    vec3 rs = m.rs;
    vec3 F = schlick(rs, vh);
    float norm = sqrt((expU + 1.0) * (expV + 1.0)) / (8.0 * PI);
    vec3 rhoS =
        F * (norm * guardedPow(nh, exponent) / (vh * max(floorCosine(nl), floorCosine(nv))));
    vec3 rhoD = (28.0 / (23.0 * PI)) * m.rd * (1.0 - rs) *
                ((1.0 - pow5(1.0 - 0.5 * nl)) * (1.0 - pow5(1.0 - 0.5 * nv)));
    return PI * nl * (DIFFUSE_PART(rhoD) + SPECULAR_PART(rhoS));
}
