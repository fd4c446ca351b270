#version 450
#extension GL_GOOGLE_include_directive : require
// The resolve's triangles: two per tile the partial layer listed (layers.glsl), from the
// vertex index alone (no vertex buffer), in the target's pixels. A tile past the target's
// edge is clipped by the viewport.
#define TP3_LAYERS_VERTEX
#include "layers.glsl"

void main() {
    const uint corner = uint(gl_VertexIndex) % 6u;  // (0,0) (1,0) (0,1), (1,0) (1,1) (0,1)
    const uint tile = tileData[tileGrid.x * tileGrid.y + uint(gl_VertexIndex) / 6u];
    const uvec2 at = uvec2(tile % tileGrid.x + ((0x1Au >> corner) & 1u), tile / tileGrid.x + ((0x34u >> corner) & 1u));
    gl_Position = vec4(vec2(at * kLayerTile) / vec2(tileGrid.zw) * 2.0 - 1.0, 0.0, 1.0);
}
