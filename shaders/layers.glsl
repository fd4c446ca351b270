// The per-pixel lists of partly transparent fragments (engine/render/layers.h): each
// pixel's head, and the nodes, appended by model_partial.frag and composited in depth order by
// layers_resolve.frag.
#ifndef TP3_LAYERS_GLSL
#define TP3_LAYERS_GLSL

const uint kEndOfList = 0xFFFFFFFFu;

layout(std430, set = 1, binding = 0) buffer LayerHeads {
    uint heads[];  // per pixel, row by row: the last node appended there, or kEndOfList
};

// A node: the colour as two half-float pairs, the depth, the next node of the pixel.
layout(std430, set = 1, binding = 1) buffer LayerNodes {
    uint count;     // nodes asked for this frame (may exceed capacity: the CPU grows the buffer)
    uint capacity;
    uint width;     // of the target, in pixels
    uint pad;
    uvec4 nodes[];
};

uint pixelIndex() { return uint(gl_FragCoord.y) * width + uint(gl_FragCoord.x); }

// A node's depth key, in the partial layer: the fragment's distance along the view axis, linear,
// so that surfaces keep their order at any near plane (gl_FragCoord.z crowds them towards 1 as
// the near plane closes in: at near 1e-4 and 35 units away, surfaces 0.37 apart had one value).
// Perspective: 1/gl_FragCoord.w is the clip w, -z in eye space. Orthographic (w = 1):
// gl_FragCoord.z is already linear in eye z. A positive float whose bits order as the value;
// its lowest bit says back (1) or front (0) face, so that where a fold makes two of them equal
// the front face comes first, whatever the triangle order.
#ifdef TP3_LAYER_KEY
uint layerKey() {
    float key = draw.matrProj[3][3] == 0.0 ? 1.0 / gl_FragCoord.w : gl_FragCoord.z;
    return (floatBitsToUint(max(key, 0.0)) & ~1u) | (frontFacing() ? 0u : 1u);
}
#endif

#endif
