#version 450
#extension GL_GOOGLE_include_directive : require
// Composites each pixel's partly transparent fragments in depth order, nearest first, and
// blends the result over what is drawn (premultiplied: ONE, ONE_MINUS_SRC_ALPHA), which is the
// opaque layer and everything behind it.
#include "layers.glsl"

layout(location = 0) out vec4 outColour;

// More partly transparent fragments than this in one pixel (no model of the course comes
// close: the teapot stacks about eight surfaces) and the farthest are left out.
const int kMaxLayers = 16;
// A list is walked at most this far. llvmpipe runs every lane of a group through a loop, and
// a lane it masks (killed, or outside the triangle) reads zeros: an empty list (layers.glsl's
// links), but a discarded lane would read its own list on. So: no discard before the walks,
// and a bound on each.
const uint kMaxWalk = 256u;

// Fragments are ordered by their key (layers.glsl's layerKey: distance, then front before
// back), then by colour, so that the order is the same whatever the order in which they came
// (the test reverses the triangles). Keys are positive floats: their bits order as they do.
bool before(uint z, uvec2 c, uint bestZ, uvec2 bestC) {
    return z < bestZ || (z == bestZ && (c.x < bestC.x || (c.x == bestC.x && c.y < bestC.y)));
}

void main() {
    uint head = heads[pixelIndex()];  // kEndOfList: nothing partly transparent here
    // A merged frame's nodes were tested against the depth drawn before them only: those at or
    // behind the final opaque depth (the depth test's LESS fails) are left out.
    const bool filtered = merged != 0u;
    const float opaque = filtered ? opaqueDepth[pixelIndex()] : 1.0;
    // Selection rather than a sorted array: llvmpipe keeps a dynamically indexed local array
    // in memory lane by lane, which made this pass fifty times slower. Each round walks the
    // list for the nearest fragment after the previous one (a few fragments a pixel).
    vec3 c = vec3(0.0);
    float a = 0.0;
    uint lastZ = 0u;  // below every key, with a colour below every colour
    uvec2 lastC = uvec2(0u);
    for (int layer = 0; layer < kMaxLayers && a < 1.0;) {
        uint bestZ = 0xFFFFFFFFu;
        uvec2 bestC = uvec2(0xFFFFFFFFu);
        int copies = 0;  // fragments with exactly that depth and colour
        for (uint link = head, walked = 0u; link != kEndOfList && walked < kMaxWalk; ++walked) {
            uvec4 v = nodes[link - 1u];
            const bool hidden = filtered && !(nodeDepth[link - 1u] < opaque);
            link = v.w;
            if (hidden) continue;
            uint z = v.z;
            if (!before(lastZ, lastC, z, v.xy)) continue;  // composited already
            if (before(z, v.xy, bestZ, bestC)) {
                bestZ = z;
                bestC = v.xy;
                copies = 1;
            } else if (z == bestZ && v.xy == bestC) {
                ++copies;
            }
        }
        if (copies == 0) break;
        vec4 f = vec4(unpackHalf2x16(bestC.x), unpackHalf2x16(bestC.y));
        for (int k = 0; k < copies && layer < kMaxLayers; ++k, ++layer) {
            c += (1.0 - a) * f.a * f.rgb;
            a += (1.0 - a) * f.a;
        }
        lastZ = bestZ;
        lastC = bestC;
    }
    outColour = vec4(c, a);  // 0 where the list is empty: the blend keeps what is drawn exactly
}
