// The model's fragment stage as a function, shared by model.frag (what most passes draw) and
// model_partial.frag (the partly transparent fragments of the transparent-texel mode).
#ifndef TP3_SURFACE_GLSL
#define TP3_SURFACE_GLSL
#include "lighting.glsl"

layout(location = 0) in vec3 eyePosition;
layout(location = 1) in vec3 eyeNormal;
layout(location = 2) in vec2 texCoord;
layout(location = 3) in vec4 gouraudColour;
layout(location = 4) in vec4 gouraudBack;
layout(location = 5) flat in uint geometryFrontFacing;  // model.geom's: 1 front, 0 back
layout(location = 6) in vec3 corner;       // the filled wireframe's (model.vert)

// The filled wireframe (SC_FILLED_WIREFRAME): a fragment is on an edge where its sample lies
// at most half a pixel from the edge along the screen axis the edge crosses more steeply,
// the one-pixel-wide parallelogram Vulkan rasterizes a line as. corner[k] is 0 on the edge
// opposite corner k and, within a pixel of it, as good as linear on screen, so the larger of
// |dFdx| and |dFdy| of it is its change per pixel along that axis. At exactly half a pixel (an edge on a pixel boundary, the
// samples on both sides that far) the fragment stays: a silhouette edge, with a triangle on
// one side only, would otherwise lose all its pixels. The oracle's test is the same
// (engine/reference/oracle.cpp).
bool offTheEdges() {
    vec3 halfPixel = 0.5 * max(abs(dFdx(corner)), abs(dFdy(corner)));
    return all(greaterThan(corner, halfPixel));
}

// With a geometry stage the facing comes from it (blocks.glsl, SC_GEOMETRY_FACING): the
// specialized fragment shader then does not read gl_FrontFacing at all.
bool frontFacing() { return SC_GEOMETRY_FACING == 1 ? geometryFrontFacing != 0u : gl_FrontFacing; }

// Texture coordinates this far from the origin (in repeats) are wrapped before the fetch. The
// course's are within a few repeats; Mesa 22.3's llvmpipe interpolates values of huge magnitude
// at a few pixels of sliver triangles (the cone's apex seen edge-on), and its anisotropic
// sampler then took most of a second for one 361x228 frame (README, "Soak"). REPEAT makes the
// wrap invisible; every other pixel samples exactly as before. A select, not a branch, and the
// fetch in uniform control flow (its implicit derivatives).
const float kFarCoordinate = 1024.0;

vec4 texel(vec2 uv) {
    bool far = !(max(abs(uv.x), abs(uv.y)) < kFarCoordinate);  // NaN included
    vec2 wrapped = any(isnan(uv)) ? vec2(0.0) : fract(uv);
    return texture(laTexture, far ? wrapped : uv);
}

// What the fragment's colour needs from its quad (derivatives, the implicit texture LOD),
// taken first, in uniform control flow, so that a layer may discard before the lighting.
struct SurfaceInputs {
    vec3 dPdx, dPdy;
    vec4 texel;  // (1,1,1,1) when untextured or showing normals: no fetch then
    bool back;   // lit as the back side (two-sided lighting)
};

SurfaceInputs surfaceInputs() {
    SurfaceInputs i;
    // Two-sided lighting (OpenGL's GL_LIGHT_MODEL_TWO_SIDE): a back face is lit as the other
    // side of the surface; one-sided, it is lit like the front.
    i.back = twoSided() && !frontFacing();
    // Lambert without a geometry stage (E3, the report's question 1): the face's plane from the
    // screen derivatives of the position.
    i.dPdx = dFdx(eyePosition);
    i.dPdy = dFdy(eyePosition);
    i.texel = textured() && !normalsAsColour() ? texel(texCoord) : vec4(1.0);
    return i;
}

// The alpha surfaceFragment(i) will have, by the same operations, without the lighting: the
// lit alpha is a material constant (Phong, Lambert), the interpolated vertex alpha (Gouraud)
// or 1 (normals), times the texel's opacity in the transparent mode.
float surfaceAlpha(SurfaceInputs i) {
    float lit = illuminationModel() == 1 ? clamp(i.back ? gouraudBack : gouraudColour, 0.0, 1.0).a
                                         : (normalsAsColour() ? 1.0 : FrontMaterial.diffuseProduct.a);
    return textured() && !normalsAsColour() ? textureColour(vec4(0.0, 0.0, 0.0, lit), i.texel).a : lit;
}

// What the fragment shows, before any blending.
vec4 surfaceFragment(SurfaceInputs i) {
    vec4 colour;
    if (illuminationModel() == 1) {
        // interpolation overshoots [0,1] by ~1e-4
        colour = clamp(i.back ? gouraudBack : gouraudColour, 0.0, 1.0);
    } else {
        // Phong (E1) renormalises the interpolated normal; Lambert's is constant per face.
        vec3 N = unitOr(eyeNormal, vec3(0.0, 0.0, 1.0));
        if (illuminationModel() == 0 && lambertByDerivatives()) {
            // Window y grows downward, so dPdx x dPdy points away from the eye: a front face's
            // outward normal is its opposite, a back face's the product itself. A zero-area
            // triangle has none: the vertex normal stays, as in model.geom.
            vec3 face = normalizeScaled(cross(i.dPdx, i.dPdy), vec3(0.0));
            if (face != vec3(0.0)) N = frontFacing() ? -face : face;
        }
        colour = surfaceColour(eyePosition, i.back ? -N : N);
    }
    if (textured() && !normalsAsColour()) colour = textureColour(colour, i.texel);
    return colour;
}

#endif
