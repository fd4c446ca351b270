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

// With a geometry stage the facing comes from it (blocks.glsl, SC_GEOMETRY_FACING): the
// specialized fragment shader then does not read gl_FrontFacing at all.
bool frontFacing() { return SC_GEOMETRY_FACING == 1 ? geometryFrontFacing != 0u : gl_FrontFacing; }

// What the fragment shows, before any blending.
vec4 surfaceFragment() {
    // Two-sided lighting (OpenGL's GL_LIGHT_MODEL_TWO_SIDE): a back face is lit as the other
    // side of the surface; one-sided, it is lit like the front.
    bool back = twoSided() && !frontFacing();
    // Lambert without a geometry stage (E3, the report's question 1): the face's plane from the
    // screen derivatives of the position, taken here, in uniform control flow.
    vec3 dPdx = dFdx(eyePosition), dPdy = dFdy(eyePosition);
    vec4 colour;
    if (illuminationModel() == 1) {
        // interpolation overshoots [0,1] by ~1e-4
        colour = clamp(back ? gouraudBack : gouraudColour, 0.0, 1.0);
    } else {
        // Phong (E1) renormalises the interpolated normal; Lambert's is constant per face.
        vec3 N = unitOr(eyeNormal, vec3(0.0, 0.0, 1.0));
        if (illuminationModel() == 0 && lambertByDerivatives()) {
            // Window y grows downward, so dPdx x dPdy points away from the eye: a front face's
            // outward normal is its opposite, a back face's the product itself. A zero-area
            // triangle has none: the vertex normal stays, as in model.geom.
            vec3 face = normalizeScaled(cross(dPdx, dPdy), vec3(0.0));
            if (face != vec3(0.0)) N = frontFacing() ? -face : face;
        }
        colour = surfaceColour(eyePosition, back ? -N : N);
    }
    // No texture fetch when there is no texture (nor when showing normals).
    if (textured() && !normalsAsColour()) colour = textureColour(colour, texture(laTexture, texCoord));
    return colour;
}

#endif
