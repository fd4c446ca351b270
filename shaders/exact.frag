#version 450
#extension GL_GOOGLE_include_directive : require
// The exact surface: one ray per pixel centre against the model's true shape, lit per point with
// its exact normal by the shared lighting (untextured: the frame's uniforms, whose material is
// already white where the state textures without its colour, as the reference's). The GPU twin
// of castExact + shadeExact (engine/reference/exact.h). Alpha 1 where the ray hits; elsewhere
// nothing is written, so the clear (alpha 0) marks the background for the lens pass.
#define TP3_OWN_PUSH_CONSTANTS
#include "lighting.glsl"
#include "exact_shapes.glsl"

layout(push_constant) uniform ExactMatrices {
    // inverse(projection * view * model) applied to (window x, window y, depth, 1): the pixel
    // centre gl_FragCoord at depth 0 is the ray's start on the near plane, at depth 1 its end.
    mat4 pixelToShape;
    mat4 modelView;
} exact;

// Which true shape (the CPU's hasExactShape models): 0 cube (both), 1 sphere, 2 torus,
// 3 cylinder, 4 cone.
layout(constant_id = 16) const int SC_SHAPE = 0;

layout(location = 0) out vec4 outColour;

ExactHit intersectShape(vec3 o, vec3 d, float tMin) {
    if (SC_SHAPE == 1) return intersectSphere(o, d, tMin, 1.0);
    if (SC_SHAPE == 2) return intersectTorus(o, d, tMin, 0.4, 0.8);
    if (SC_SHAPE == 3) return intersectFrustum(o, d, tMin, 0.3, 0.3, 3.0);
    if (SC_SHAPE == 4) return intersectFrustum(o, d, tMin, 0.0, 0.5, 3.0);
    return intersectCube(o, d, tMin, 1.0);
}

vec3 shapeCentre() { return SC_SHAPE >= 3 ? vec3(0.0, 0.0, 1.5) : vec3(0.0); }

void main() {
    vec4 a = exact.pixelToShape * vec4(gl_FragCoord.xy, 0.0, 1.0);
    vec4 b = exact.pixelToShape * vec4(gl_FragCoord.xy, 1.0, 1.0);
    vec3 nearPoint = a.xyz / a.w, farPoint = b.xyz / b.w;
    vec3 ray = farPoint - nearPoint;
    float rayLength = length(ray);
    if (!(rayLength > 0.0)) discard;
    vec3 d = ray / rayLength;
    // The ray from its point nearest the shape's centre: the near plane is at -shift, the far
    // plane at rayLength - shift.
    float shift = dot(shapeCentre() - nearPoint, d);
    vec3 o = nearPoint + shift * d;
    ExactHit hit = intersectShape(o, d, -shift);
    if (hit.t < -shift || hit.t > rayLength - shift) discard;  // a miss, or beyond the far plane
    vec3 P = (exact.modelView * vec4(o + hit.t * d, 1.0)).xyz;
    vec3 N = normalize(transpose(inverse(mat3(exact.modelView))) * hit.normal);
    outColour = vec4(lightColour(P, N).rgb, 1.0);
}
