#version 450
#extension GL_GOOGLE_include_directive : require
#include "surface.glsl"

layout(location = 0) out vec4 outColour;

// Transparent texels (E12) are drawn in layers (engine/render/layers.h): this pass
// draws what the layer keeps and leaves the rest out, colour and depth alike.
// 0 everything, 1 the opaque fragments only, 2 blended: all but the fully transparent ones
layout(constant_id = 14) const int SC_LAYER = 0;

void main() {
    // The filled wireframe's fragments off the edges go first, before any fetch or lighting:
    // llvmpipe then skips whole the 4x4 blocks inside the triangles. It shades a quad's lanes
    // together, masking the discarded ones, so the derivatives taken after are still the
    // quad's (the filled wireframe is for llvmpipe: render/wireframe.h).
    if (SC_FILLED_WIREFRAME == 1 && offTheEdges()) discard;
    SurfaceInputs i = surfaceInputs();
    // Partly or fully transparent: not in the opaque layer (a fully transparent fragment is in
    // no layer: it writes nothing, so what lies behind it shows whatever the triangle order).
    // Decided before the lighting: llvmpipe skips the rest of a block whose lanes all left.
    if (SC_LAYER == 1 && !(surfaceAlpha(i) >= 1.0)) discard;
    // Blended: a fully transparent fragment writes no depth either, so that a back face's
    // does not hide the front face at the same depth (a fold).
    if (SC_LAYER == 2 && !(surfaceAlpha(i) > 0.0)) discard;
    outColour = surfaceFragment(i);
}
