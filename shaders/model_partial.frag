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
    appendFragment(surfaceFragment(i));
}
