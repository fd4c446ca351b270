#version 450
#extension GL_GOOGLE_include_directive : require
// The accuracy lens: from the frame and the exact image (exact.frag, alpha 0 where it missed),
// writes what the lens shows (the exact image or the error map) and counts
// the error over the pixels off the silhouette, as tp3-bench's measureError does: pixels that
// the exact surface and the frame both cover and where no neighbour's exact coverage differs.
#define TP3_OWN_PUSH_CONSTANTS
#include "blocks.glsl"

layout(set = 1, binding = 0) uniform sampler2D frameImage;
layout(set = 1, binding = 1) uniform sampler2D exactImage;
// Per frame slot: histograms of the channel differences and of each pixel's worst channel
// (sums of 32-bit squares would overflow at 900x600), in 1/255.
struct LensCounts {
    uint channel[256];
    uint worst[256];
};
layout(std430, set = 1, binding = 2) buffer LensStats { LensCounts counts[]; } stats;

layout(push_constant) uniform LensPush {
    vec4 background;  // the state's, as the frame clears to it
    int mode;         // 1 the exact image, 2 the error map
    uint slot;
} lens;

layout(location = 0) out vec4 outColour;

bool coveredAt(ivec2 p) { return texelFetch(exactImage, p, 0).a > 0.5; }

// The scale of the test artifacts' diff.png (tests/artifacts.cpp): a factor of 4 a stop, blue at
// 1/255, cyan 4, green 16, yellow 64, red 255.
vec3 errorColour(int difference) {
    const vec3 stops[5] = vec3[](vec3(0, 64, 255), vec3(0, 220, 255), vec3(0, 255, 64), vec3(255, 230, 0),
                                 vec3(255, 0, 0));
    float t = log2(float(clamp(difference, 1, 255))) / 2.0;
    int i = min(int(t), 3);
    float f = min(t - float(i), 1.0);
    return floor(mix(stops[i], stops[i + 1], f) + 0.5) / 255.0;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(exactImage, 0);
    vec4 frame = texelFetch(frameImage, p, 0);
    vec4 exactTexel = texelFetch(exactImage, p, 0);
    bool covered = exactTexel.a > 0.5;
    ivec3 f8 = ivec3(round(frame.rgb * 255.0));
    ivec3 e8 = covered ? ivec3(round(exactTexel.rgb * 255.0)) : ivec3(round(clamp(lens.background.rgb, 0.0, 1.0) * 255.0));
    ivec3 bg8 = ivec3(round(clamp(lens.background.rgb, 0.0, 1.0) * 255.0));
    ivec3 diff = abs(f8 - e8);
    int worst = max(diff.r, max(diff.g, diff.b));

    bool silhouette = false;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 q = p + ivec2(dx, dy);
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
            silhouette = silhouette || coveredAt(q) != covered;
        }
    bool drawn = f8 != bg8;
    if (drawn && covered && !silhouette) {
        atomicAdd(stats.counts[lens.slot].channel[diff.r], 1u);
        atomicAdd(stats.counts[lens.slot].channel[diff.g], 1u);
        atomicAdd(stats.counts[lens.slot].channel[diff.b], 1u);
        atomicAdd(stats.counts[lens.slot].worst[worst], 1u);
    }

    if (lens.mode == 1) {
        // The reference's alpha: the material's where the surface is, the background's elsewhere.
        outColour = covered ? vec4(exactTexel.rgb, FrontMaterial.diffuseProduct.a) : clamp(lens.background, 0.0, 1.0);
    } else if (worst > 0) {
        outColour = vec4(errorColour(worst), 1.0);
    } else {  // no error: the exact image, dark grey
        float grey = float((e8.r * 2 + e8.g * 5 + e8.b) / 32) / 255.0;
        outColour = vec4(vec3(grey), 1.0);
    }
}
