#version 450
#extension GL_GOOGLE_include_directive : require
// The opaque and partly transparent layers in one pass (the filled wireframe's: engine/render/layers.h):
// an opaque fragment is drawn as model.frag's opaque layer draws it, a partly transparent one
// joins its pixel's list and writes neither colour nor depth, a fully transparent one nothing.
// No early fragment tests (a partial fragment must not write depth), so a partial fragment is
// tested against the depth drawn so far only: the resolve leaves out the nodes behind the final
// opaque depth (layers_resolve.frag).
#include "surface.glsl"
#define TP3_LAYER_KEY
#include "layers.glsl"

layout(location = 0) out vec4 outColour;

void main() {
    if (SC_FILLED_WIREFRAME == 1 && offTheEdges()) discard;  // first, as in model.frag
    SurfaceInputs i = surfaceInputs();
    float alpha = surfaceAlpha(i);  // before the lighting, as in model.frag
    if (!(alpha > 0.0)) discard;
    vec4 colour = surfaceFragment(i);
    if (alpha >= 1.0) {
        outColour = colour;
        return;
    }
    // A frame cut into bands: the first band's rows here, the others' by the partial layer.
    if (uint(gl_FragCoord.y) < mergedRows) appendFragment(colour);
    discard;
}
