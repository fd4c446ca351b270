#version 450
#extension GL_GOOGLE_include_directive : require
// The partly transparent layer: the depth test against the opaque layer happens before the
// shader (its stores must not be made for hidden fragments), no colour or depth is written,
// and each fragment with 0 < alpha < 1 joins its pixel's list.
layout(early_fragment_tests) in;
#include "surface.glsl"
#define TP3_LAYER_KEY
#include "layers.glsl"

void main() {
    if (SC_FILLED_WIREFRAME == 1 && offTheEdges()) discard;  // first, as in model.frag
    SurfaceInputs i = surfaceInputs();
    // Opaque (drawn already) or fully transparent: decided before the lighting, and by discard,
    // which lets llvmpipe skip the rest of a block whose lanes all left (a return does not).
    float alpha = surfaceAlpha(i);
    if (!(alpha > 0.0 && alpha < 1.0)) discard;
    vec4 colour = surfaceFragment(i);
    uint node = atomicAdd(count, 1u);
    if (node >= capacity) return;  // counted: the CPU grows the buffer or cuts the frame into bands, and draws it again
    uint next = atomicExchange(heads[pixelIndex()], node + 1u);  // a link: layers.glsl
    nodes[node] = uvec4(packHalf2x16(colour.rg), packHalf2x16(colour.ba), layerKey(), next);
    markTile();
}
