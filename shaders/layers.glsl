// The per-pixel lists of partly transparent fragments (engine/render/layers.h): each
// pixel's head, and the nodes, appended by model_partial.frag and composited in depth order by
// layers_resolve.frag.
#ifndef TP3_LAYERS_GLSL
#define TP3_LAYERS_GLSL

// A link (a head, a node's next) is the node's index + 1, so that 0 ends a list: a lane that
// llvmpipe masks (outside the triangle, the scissor or the frame) reads zeros, and must find an
// empty list there, not node 0 whose next is 0, which its group would walk to the bound.
const uint kEndOfList = 0u;

// The resolve's vertex stage only reads (a device need not allow stores there:
// vertexPipelineStoresAndAtomics, not enabled).
#ifdef TP3_LAYERS_VERTEX
#define TP3_LAYERS_ACCESS readonly
#else
#define TP3_LAYERS_ACCESS
#endif

layout(std430, set = 1, binding = 0) TP3_LAYERS_ACCESS buffer LayerHeads {
    uint heads[];  // per pixel, row by row: the link to the last node appended there
};

// A node: the colour as two half-float pairs, the depth key, the next node of the pixel.
layout(std430, set = 1, binding = 1) TP3_LAYERS_ACCESS buffer LayerNodes {
    uint count;     // nodes asked for this frame (may exceed capacity: the CPU grows the buffer)
    uint capacity;
    uint width;     // of the target, in pixels
    // The frame's partial fragments were appended by model_merged.frag, which tests them against
    // the depth drawn so far only: the resolve leaves out those behind the final opaque depth.
    uint merged;
    uint mergedRows;  // model_merged.frag appends the rows above this one only (the first band's)
    uint pad0, pad1, pad2;
    uvec4 nodes[];
};

// Each node's window depth (gl_FragCoord.z as the depth test sees it), beside its key: what the
// resolve compares with the opaque depth of a merged frame.
layout(std430, set = 1, binding = 3) TP3_LAYERS_ACCESS buffer LayerNodeDepths {
    float nodeDepth[];
};

// A merged frame's opaque depth, per pixel as the heads, copied from the depth attachment
// after the model is drawn (within the rectangle the model covers).
layout(std430, set = 1, binding = 4) TP3_LAYERS_ACCESS buffer LayerOpaqueDepth {
    float opaqueDepth[];
};

// The tiles of kLayerTile x kLayerTile pixels that hold a list, so that the resolve shades
// those only (engine/render/layers.h): most of the model's rectangle has none, and llvmpipe
// pays a fragment's shader there all the same. The partial layer marks a tile the first time a
// node lands in it and appends the tile's six corners to the resolve's indirect draw.
const uint kLayerTile = 16u;

layout(std430, set = 1, binding = 2) TP3_LAYERS_ACCESS buffer LayerTiles {
    uint tileVertices;   // VkDrawIndirectCommand: 6 per tile listed
    uint tileInstances;  // 1
    uint tileFirstVertex;
    uint tileFirstInstance;
    uvec4 tileGrid;      // tiles across, tiles down, the target's width and height in pixels
    // tileGrid.x * tileGrid.y marks (0: no list), then as many listed tiles, then tile 0 for
    // the off-screen first draw (render/first_draws.h), whatever the lists hold
    uint tileData[];
};

#ifndef TP3_LAYERS_VERTEX
uint pixelIndex() { return uint(gl_FragCoord.y) * width + uint(gl_FragCoord.x); }

// Called by a fragment that has joined its pixel's list.
void markTile() {
    const uvec2 t = uvec2(gl_FragCoord.xy) / kLayerTile;
    const uint tile = t.y * tileGrid.x + t.x;
    if (atomicExchange(tileData[tile], 1u) == 0u)
        tileData[tileGrid.x * tileGrid.y + atomicAdd(tileVertices, 6u) / 6u] = tile;
}
#endif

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

// A partly transparent fragment joins its pixel's list (model_partial.frag, model_merged.frag).
// Its window depth is kept clamped to [0, 1], as llvmpipe's depth test clamps it (Vulkan's
// depth range without VK_EXT_depth_range_unrestricted), so that the resolve's comparison with
// the opaque depth is the depth test's, bit for bit.
void appendFragment(vec4 colour) {
    uint node = atomicAdd(count, 1u);
    if (node >= capacity) return;  // counted: the CPU grows the buffer or cuts the frame into bands, and draws it again
    uint next = atomicExchange(heads[pixelIndex()], node + 1u);  // a link: kEndOfList
    nodes[node] = uvec4(packHalf2x16(colour.rg), packHalf2x16(colour.ba), layerKey(), next);
    nodeDepth[node] = clamp(gl_FragCoord.z, 0.0, 1.0);
    markTile();
}
#endif

#endif
