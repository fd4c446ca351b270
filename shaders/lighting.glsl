// The lighting equations of the statement (§7), shared by every stage that lights.
// Everything is in eye space. What depends only on the frame (cosines of the cone, light x
// material products, the scene colour) comes from the CPU in the blocks' derived fields.
#ifndef TP3_LIGHTING_GLSL
#define TP3_LIGHTING_GLSL
#include "blocks.glsl"

// ---- guards for the singular points (tests/render/stability_cases.h). Each says which hard case it serves; the CPU
// oracle (engine/reference/oracle_lighting.cpp) has the same ones, so both agree on the limits.
// guarded() false (the benchmark's variant only) leaves the textbook expressions.

// v / |v|, or `fallback` where v has no direction. v is divided by its largest component first,
// so |v|^2 neither underflows (a 1e-25 mesh normal, a tiny triangle's cross product) nor
// overflows (1e25): only 0, inf or a NaN from upstream take the fallback. For what a vertex or
// a primitive computes once; a fragment's interpolated unit normal needs only unitOr.
vec3 normalizeScaled(vec3 v, vec3 fallback) {
    if (!guarded()) return normalize(v);
    vec3 a = abs(v);
    float m = max(a.x, max(a.y, a.z));
    if (!(m > 0.0) || isinf(m)) return fallback;
    return normalize(v / m);
}

// v / |v| for a v of moderate length (an interpolated unit normal, L + O), `fallback` at 0.
vec3 unitOr(vec3 v, vec3 fallback) {
    float v2 = dot(v, v);
    if (!guarded()) return v * inversesqrt(v2);
    return v2 > 0.0 ? v * inversesqrt(v2) : fallback;
}

// x^e for the clamped cosines of the highlight and the spot, continuous in e down to e = 0:
// 0 where x <= 0 for every e (0^0 := 0, the limit of 0^e as e -> 0, so shininess 0 does not
// flash the unlit ring white; pow(0,0) is 0 on lavapipe, 1 or NaN elsewhere); 1 where x > 0
// and e = 0 (pow may compute 0 * log2 x = NaN); a cosine rounded above 1 counts as 1 (an
// exponent of 1e4 would amplify the excess).
float lobe(float x, float e) {
    if (!guarded()) return pow(max(x, 0.0), e);
    if (!(x > 0.0)) return 0.0;
    return e > 0.0 ? pow(min(x, 1.0), e) : 1.0;
}

// Factor of the spot for a point whose direction toward the light is L (unit, or 0 when the
// light is at the point). Where the angle to the axis is undefined (L = 0, or a zero spot
// direction: spotAxis = 0), cos gamma = 0: 90 degrees, outside any cone under 90 and on the
// edge of a 90-degree one (which excludes it). Cutoff 0 is an empty cone (spotCosCutoff 2).
float spotFactor(vec3 L) {
    float cosGamma = -dot(L, LightSource[0].spotAxis);
    float cosCutoff = LightSource[0].spotCosCutoff;
    if (!direct3DSpot())  // OpenGL style: hard edge at delta
        return cosGamma > cosCutoff ? lobe(cosGamma, LightSource[0].spotExponent) : 0.0;
    // Direct3D style: linear from the outer cone up to delta. Edges that meet (90 degrees, or
    // closer than float resolution: c = 0 with a cone under a degree) have no ramp: the 0/0
    // quotient's limit, a step at delta (spotInvWidth 0).
    float ramp = clamp((cosGamma - LightSource[0].spotCosOuter) * LightSource[0].spotInvWidth, 0.0, 1.0);
    float step = cosGamma > cosCutoff ? 1.0 : 0.0;
    return LightSource[0].spotInvWidth > 0.0 ? ramp : step;
}

// The non-local viewer looks along +z; a local one from the eye (a point at the eye, such as a
// Gouraud vertex there: the non-local direction).
vec3 viewDirection(vec3 P) { return localViewer() ? unitOr(-P, vec3(0.0, 0.0, 1.0)) : vec3(0.0, 0.0, 1.0); }

// Specular dot product of Phong (R.O) or Blinn (B.N); lobe() ignores it where it is <= 0.
float specularDot(vec3 N, vec3 L, vec3 O) {
    // L = -O (the light straight behind the point, seen from its other side): no half vector,
    // no highlight (B := 0, the limit there as N turns toward L).
    if (blinnSpecular()) return dot(unitOr(L + O, vec3(0.0)), N);
    return dot(reflect(-L, N), O);
}

// Fixed-function attenuation at distance dist. Past 1e15 the distance attenuates as 1e15 (a
// light at float max is inf away, and 0 x inf is NaN); a denominator of 0 (all coefficients 0)
// is an infinitely bright light: 1e10, so that 0 x att stays 0.
float attenuation(float dist) {
    float d = guarded() ? min(dist, 1e15) : dist;
    float q = LightSource[0].constantAttenuation + LightSource[0].linearAttenuation * d +
              LightSource[0].quadraticAttenuation * d * d;
    return 1.0 / (guarded() ? max(q, 1e-10) : q);
}

// The lit colour at eye-space point P with unit normal N, clamped to [0,1].
vec4 lightColour(vec3 P, vec3 N) {
    // Toward the light, scaled by the CPU so that |u|^2 stays finite for a light (or a scene)
    // beyond 1e15; in any other scene positionScale is 1 and u is exactly position - P.
    vec3 u = LightSource[0].positionScaled - P * LightSource[0].positionScale;
    float u2 = dot(u, u);
    float inverseLength = inversesqrt(u2);
    // The light exactly at the point (a vertex under it): no direction, L := 0: no diffuse,
    // no highlight, 90 degrees off the spot axis (the limit along the surface).
    bool atLight = guarded() && !(u2 > 0.0);
    vec3 L = atLight ? vec3(0.0) : u * inverseLength;
    float NdotL = dot(N, L);
    vec3 colour = FrontMaterial.ambientProduct.rgb + FrontMaterial.diffuseProduct.rgb * max(NdotL, 0.0);
    if (specularTerm()) {
        // No highlight where N.L <= 0 (the light behind the surface: nothing leaks).
        float spec = NdotL > 0.0 ? lobe(specularDot(N, L, viewDirection(P)), FrontMaterial.shininess) : 0.0;
        colour += FrontMaterial.specularProduct.rgb * spec;
    }
    if (attenuationVaries())
        colour *= attenuation(atLight ? 0.0 : u2 * inverseLength * LightSource[0].distanceScale);
    // The spot factor scales the whole light contribution, its ambient part included.
    if (spotLight()) colour *= spotFactor(L);
    if (sceneColourTerm()) colour += LightModel.sceneColour.rgb;
    return vec4(clamp(colour, 0.0, 1.0), FrontMaterial.diffuseProduct.a);
}

vec4 normalColour(vec3 N) { return vec4(0.5 + 0.5 * N, 1.0); }

// What a surface point shows: its lit colour, or its normal when debugging.
vec4 surfaceColour(vec3 P, vec3 N) {
    return normalsAsColour() ? normalColour(N) : lightColour(P, N);
}

// How black a texel is: 1 for pure black, 0 from 0.1 up (a black texel has r, g and b below
// about 0.1); smooth between, so the anti-aliased edges of the checkerboard stay smooth.
float blackness(vec3 texel) {
    return 1.0 - smoothstep(0.0, 0.1, max(texel.r, max(texel.g, texel.b)));
}

// The lit colour modulated by the texel (E8), with the black-texel mode (E12): black
// (colour x texel), half-coloured (half the lit colour on black texels) or transparent
// (alpha from the blackness, drawn by the blended pipeline).
vec4 textureColour(vec4 lit, vec4 texel) {
    int mode = blackTexelMode();
    if (mode == 0) return vec4(lit.rgb * texel.rgb, lit.a);
    float k = blackness(texel.rgb);
    if (mode == 1) return vec4(lit.rgb * mix(texel.rgb, vec3(0.5), k), lit.a);
    return vec4(lit.rgb * texel.rgb, lit.a * (1.0 - k));
}

#endif
