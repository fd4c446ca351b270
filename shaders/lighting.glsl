// The lighting equations of the statement (§7), shared by every stage that lights.
// Everything is in eye space.
#ifndef TP3_LIGHTING_GLSL
#define TP3_LIGHTING_GLSL
#include "blocks.glsl"

// ---- guards for the singular points (issue 7). Each says which hard case it serves; the CPU
// oracle (engine/reference/oracle_lighting.cpp) has the same ones, so both agree on the limits.

// v / |v|, or `fallback` where v has no direction. v is divided by its largest component first,
// so |v|^2 neither underflows (a 1e-30 spot direction) nor overflows (1e30): only 0, inf or a
// NaN from upstream take the fallback.
vec3 normalizeOr(vec3 v, vec3 fallback) {
    vec3 a = abs(v);
    float m = max(a.x, max(a.y, a.z));
    if (!(m > 0.0) || isinf(m)) return fallback;
    return normalize(v / m);
}

// x^e for the clamped cosines of the highlight and the spot, continuous in e down to e = 0:
// 0 where x <= 0 for every e (0^0 := 0, the limit of 0^e as e -> 0, so shininess 0 does not
// flash the unlit ring white; pow(0,0) is 0 on lavapipe, 1 or NaN elsewhere); 1 where x > 0
// and e = 0 (pow may compute 0 * log2 x = NaN); a cosine rounded above 1 counts as 1 (an
// exponent of 1e4 would amplify the excess).
float lobe(float x, float e) {
    if (!(x > 0.0)) return 0.0;
    return e > 0.0 ? pow(min(x, 1.0), e) : 1.0;
}

// A colour of a state file is any finite number: saturated at +-1e9, so light x material x
// attenuation stays finite and never meets 0 as inf x 0 (huge colours).
vec3 colourOf(vec4 c) { return clamp(c.rgb, vec3(-1e9), vec3(1e9)); }

// Factor of the spot for a point whose direction toward the light is L (unit, or 0 when the
// light is at the point). Where the angle to the axis is undefined (L = 0, or a zero spot
// direction), it is taken as 90 degrees: cos gamma = 0.
float spotFactor(vec3 L) {
    float cutoff = LightSource[0].spotCutoff;
    if (cutoff >= 180.0) return 1.0;  // not a spot: a point light
    if (cutoff <= 0.0) return 0.0;    // cutoff 0: an empty cone (no pixel on the axis lit)
    // A zero spot direction (a middle drag through 0) has no axis: D := 0, so cos gamma = 0,
    // the mean of the two sides it flips between (dark for any cone under 90 degrees).
    vec3 D = normalizeOr(LightSource[0].spotDirection, vec3(0.0));
    float cosGamma = dot(-L, D);
    // Cutoff 90: exactly 0 (float cos gives -4e-8, which would light the points at 90 degrees).
    float cosDelta = cutoff == 90.0 ? 0.0 : cos(radians(cutoff));
    float c = LightSource[0].spotExponent;
    if (!direct3DSpot())  // OpenGL style: hard edge at delta
        return cosGamma > cosDelta ? lobe(cosGamma, c) : 0.0;
    // Direct3D style: linear from the outer cone (cos delta)^(1.01+c/2) up to delta.
    float cosInner = cosDelta;
    float cosOuter = lobe(cosDelta, 1.01 + c / 2.0);
    float width = cosInner - cosOuter;
    // Edges that meet (90 degrees) or closer than float resolution (c = 0 with a cone under a
    // degree): the 0/0 quotient's limit, a step at delta.
    if (width <= 1e-6) return cosGamma > cosInner ? 1.0 : 0.0;
    return clamp((cosGamma - cosOuter) / width, 0.0, 1.0);
}

// Specular dot product of Phong (R.O) or Blinn (B.N); lobe() ignores it where it is <= 0.
float specularDot(vec3 N, vec3 L, vec3 O) {
    // L = -O (the light straight behind the point, seen from its other side): no half vector,
    // no highlight (B := 0, the limit there as N turns toward L).
    if (blinnSpecular()) return dot(normalizeOr(L + O, vec3(0.0)), N);
    return dot(reflect(-L, N), O);
}

vec3 viewDirection(vec3 P) {
    // A point at the eye (a Gouraud vertex there, the camera inside the object): the
    // non-local direction.
    return LightModel.localViewer ? normalizeOr(-P, vec3(0.0, 0.0, 1.0)) : vec3(0.0, 0.0, 1.0);
}

// The lit colour at eye-space point P with unit normal N, clamped to [0,1].
vec4 lightColour(vec3 P, vec3 N) {
    vec3 toLight = LightSource[0].position.xyz - P;
    vec3 a = abs(toLight);
    float m = max(a.x, max(a.y, a.z));
    vec3 u = m > 0.0 ? toLight / m : vec3(0.0);  // scaled: |toLight|^2 overflows past 1e19
    float lu = length(u);
    // The light exactly at the point (a vertex under it): no direction, L := 0: no diffuse,
    // no highlight, 90 degrees off the spot axis (the limit along the surface).
    vec3 L = m > 0.0 ? u / lu : vec3(0.0);
    float dist = m * lu;
    vec3 O = viewDirection(P);
    // Past 1e15 the distance attenuates as 1e15 (a light at float max is inf away, and
    // 0 x inf is NaN); a denominator of 0 (all coefficients 0) is an infinitely bright light:
    // 1e10, so that 0 x att stays 0.
    float d = min(dist, 1e15);
    float att = 1.0 / max(LightSource[0].constantAttenuation +
                              LightSource[0].linearAttenuation * d +
                              LightSource[0].quadraticAttenuation * d * d,
                          1e-10);
    float NdotL = dot(N, L);
    // No highlight where N.L <= 0 (the light behind the surface: nothing leaks).
    float spec = NdotL > 0.0 ? lobe(specularDot(N, L, O), FrontMaterial.shininess) : 0.0;
    // Textured without the material colour (exercise 6): the texel is lit as a white material.
    vec3 ambient = materialColour() ? colourOf(FrontMaterial.ambient) : vec3(1.0);
    vec3 diffuse = materialColour() ? colourOf(FrontMaterial.diffuse) : vec3(1.0);
    vec3 light = colourOf(LightSource[0].ambient) * ambient +
                 colourOf(LightSource[0].diffuse) * diffuse * max(NdotL, 0.0) +
                 colourOf(LightSource[0].specular) * colourOf(FrontMaterial.specular) * spec;
    vec3 colour = colourOf(FrontMaterial.emission) + colourOf(LightModel.ambient) * ambient +
                  spotFactor(L) * att * light;
    // Alpha too: a state's diffuse alpha is any number, and a float target keeps it.
    return clamp(vec4(colour, FrontMaterial.diffuse.a), 0.0, 1.0);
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
    float k = blackness(texel.rgb);
    int mode = blackTexelMode();
    if (mode == 1) return vec4(lit.rgb * mix(texel.rgb, vec3(0.5), k), lit.a);
    if (mode == 2) return vec4(lit.rgb * texel.rgb, lit.a * (1.0 - k));
    return vec4(lit.rgb * texel.rgb, lit.a);
}

#endif
