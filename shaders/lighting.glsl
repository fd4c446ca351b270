// The lighting equations of the statement (§7), shared by every stage that lights.
// Everything is in eye space.
#ifndef TP3_LIGHTING_GLSL
#define TP3_LIGHTING_GLSL
#include "blocks.glsl"

// pow with the limits defined where GLSL leaves them undefined (x <= 0).
float powSafe(float x, float y) {
    if (x <= 0.0) return y <= 0.0 ? 1.0 : 0.0;
    return pow(x, y);
}

// Factor of the spot for a point whose direction toward the light is L (unit).
float spotFactor(vec3 L) {
    float cutoff = LightSource[0].spotCutoff;
    if (cutoff >= 180.0) return 1.0;  // not a spot: a point light
    vec3 D = normalize(LightSource[0].spotDirection);
    float cosGamma = dot(-L, D);
    float cosDelta = cos(radians(cutoff));
    float c = LightSource[0].spotExponent;
    if (!direct3DSpot())  // OpenGL style: hard edge at delta
        return cosGamma > cosDelta ? powSafe(cosGamma, c) : 0.0;
    // Direct3D style: linear from the outer cone (cos delta)^(1.01+c/2) up to delta.
    float cosInner = cosDelta;
    float cosOuter = powSafe(cosDelta, 1.01 + c / 2.0);
    float width = cosInner - cosOuter;
    if (width <= 1e-6) return cosGamma >= cosInner ? 1.0 : 0.0;  // equal edges: a step
    return clamp((cosGamma - cosOuter) / width, 0.0, 1.0);
}

// Specular dot product of Phong (R.O) or Blinn (B.N).
float specularDot(vec3 N, vec3 L, vec3 O) {
    if (blinnSpecular()) return max(dot(normalize(L + O), N), 0.0);
    return max(dot(reflect(-L, N), O), 0.0);
}

vec3 viewDirection(vec3 P) {
    return LightModel.localViewer ? normalize(-P) : vec3(0.0, 0.0, 1.0);
}

// The lit colour at eye-space point P with unit normal N, clamped to [0,1].
vec4 lightColour(vec3 P, vec3 N) {
    vec3 toLight = LightSource[0].position.xyz - P;
    float dist = length(toLight);
    vec3 L = toLight / dist;
    vec3 O = viewDirection(P);
    float att = 1.0 / (LightSource[0].constantAttenuation + LightSource[0].linearAttenuation * dist +
                       LightSource[0].quadraticAttenuation * dist * dist);
    float NdotL = dot(N, L);
    float spec = NdotL > 0.0 ? powSafe(specularDot(N, L, O), FrontMaterial.shininess) : 0.0;
    // Textured without the material colour (exercise 6): the texel is lit as a white material.
    vec3 ambient = materialColour() ? FrontMaterial.ambient.rgb : vec3(1.0);
    vec3 diffuse = materialColour() ? FrontMaterial.diffuse.rgb : vec3(1.0);
    vec3 light = LightSource[0].ambient.rgb * ambient +
                 LightSource[0].diffuse.rgb * diffuse * max(NdotL, 0.0) +
                 LightSource[0].specular.rgb * FrontMaterial.specular.rgb * spec;
    vec3 colour = FrontMaterial.emission.rgb + LightModel.ambient.rgb * ambient +
                  spotFactor(L) * att * light;
    return vec4(clamp(colour, 0.0, 1.0), FrontMaterial.diffuse.a);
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
