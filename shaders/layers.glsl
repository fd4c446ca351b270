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

#endif
