// The lighting models of LIGHTING.md, one function each: c(L) and the ambient term A.
// Each mirrors the C++ function of the same name in src/lighting/Models.cpp; the registry
// (src/lighting/Registry.cpp) names them, and the composer calls the chosen one through
// the REFLECT and AMBIENT #defines.

struct MaterialParams {
    vec3 ra;
    vec3 rd;
    vec3 rs;
    float h;
    float roughness;
    vec3 f0;
    int distribution; // 0 = beckmann, 1 = ggx
    float smoothness;
    float metalness;
    float transparency;
    float alphaX;
    float alphaY;
    float nu;
    float nv;
};

// Unit vectors in world space at the shaded point.
struct Frame {
    vec3 N;
    vec3 T;
    vec3 B;
    vec3 V;
    vec3 L;
};

const float PI = 3.14159265358979323846;

// pow() is undefined in GLSL for a zero base; a cosine of 0 gives no highlight at any h.
float guardedPow(float base, float exponent) {
    return base > 0.0 ? pow(base, exponent) : 0.0;
}

bool isLit(Frame f) { return dot(f.N, f.L) > 0.0; }

vec3 ambientStandard(MaterialParams m, vec3 Ia) { return Ia * m.ra; }
vec3 ambientNone(MaterialParams m, vec3 Ia) { return vec3(0.0); }
vec3 ambientStrauss(MaterialParams m, vec3 Ia) {
    float s = min(m.smoothness, 0.999);
    return Ia * m.rd * (1.0 - s * s * s) * (1.0 - m.transparency);
}

vec3 reflectConstant(MaterialParams m, Frame f) { return m.rd; }

vec3 reflectLambert(MaterialParams m, Frame f) { return m.rd * max(dot(f.N, f.L), 0.0); }

vec3 reflectPhong(MaterialParams m, Frame f) {
    float nDotL = dot(f.N, f.L);
    vec3 c = m.rd * max(nDotL, 0.0);
    if (isLit(f)) {
        vec3 R = 2.0 * nDotL * f.N - f.L;
        c += m.rs * guardedPow(clamp(dot(R, f.V), 0.0, 1.0), m.h);
    }
    return c;
}

vec3 reflectBlinn(MaterialParams m, Frame f) {
    vec3 c = m.rd * max(dot(f.N, f.L), 0.0);
    if (isLit(f)) {
        vec3 H = normalize(f.L + f.V);
        c += m.rs * guardedPow(clamp(dot(f.N, H), 0.0, 1.0), m.h);
    }
    return c;
}

// Placeholders until their LIGHTING.md formulas land.
vec3 reflectCookTorrance(MaterialParams m, Frame f) { return reflectLambert(m, f); }
vec3 reflectStrauss(MaterialParams m, Frame f) { return reflectLambert(m, f); }
vec3 reflectWard(MaterialParams m, Frame f) { return reflectLambert(m, f); }
vec3 reflectAshikhminShirley(MaterialParams m, Frame f) { return reflectLambert(m, f); }
