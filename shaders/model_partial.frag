#version 450
#extension GL_GOOGLE_include_directive : require
// The partly transparent layer: the depth test against the opaque layer happens before the
// shader (its stores must not be made for hidden fragments), no colour or depth is written,
// and each fragment with 0 < alpha < 1 joins its pixel's list.
layout(early_fragment_tests) in;
#include "surface.glsl"
#include "layers.glsl"

void main() {
    vec4 colour = surfaceFragment();
    if (!(colour.a > 0.0 && colour.a < 1.0)) return;  // opaque (drawn already) or fully transparent
    uint node = atomicAdd(count, 1u);
    if (node >= capacity) return;  // counted: the CPU grows the buffer and, headless, draws again
    uint next = atomicExchange(heads[pixelIndex()], node);
    nodes[node] = uvec4(packHalf2x16(colour.rg), packHalf2x16(colour.ba), floatBitsToUint(gl_FragCoord.z), next);
}
