// What the model's two geometry stages share: model.geom (Lambert's face normal, triangles
// out) and model_lines.geom (the wireframe on llvmpipe: each triangle's edges as lines).
#ifndef TP3_MODEL_GEOM_GLSL
#define TP3_MODEL_GEOM_GLSL
#include "lighting.glsl"

layout(triangles) in;  // both stages take the triangles of a triangle list

layout(location = 0) in vec3 inEyePosition[];
layout(location = 1) in vec3 inEyeNormal[];
layout(location = 2) in vec2 inTexCoord[];
layout(location = 3) in vec4 inGouraudColour[];
layout(location = 4) in vec4 inGouraudBack[];
layout(location = 5) flat in uint inGeometryFrontFacing[];  // model.vert's placeholder: unused
layout(location = 6) in vec3 inCorner[];

layout(location = 0) out vec3 eyePosition;
layout(location = 1) out vec3 eyeNormal;
layout(location = 2) out vec2 texCoord;
layout(location = 3) out vec4 gouraudColour;
layout(location = 4) out vec4 gouraudBack;
// The triangle's facing, for the fragment stage in place of gl_FrontFacing (blocks.glsl,
// SC_GEOMETRY_FACING): the sign of the determinant of the clip-space (x, y, w) of its corners,
// which is the sign of its area after the perspective divide, and stays right for a triangle
// cut by the near plane. Counter-clockwise in the flipped viewport (renderer.cpp) is front, as
// the pipelines' frontFace says; a zero determinant is a back face, as in Mesa's rasterizer.
layout(location = 5) flat out uint geometryFrontFacing;
layout(location = 6) out vec3 corner;  // the filled wireframe's (model.vert)

// The triangle's face normal, or vec3(0) for a zero-area triangle (a repeated or collinear
// corner), whose vertices then keep their own. normalizeScaled scales first, so a small
// triangle, whose |cross|^2 underflows, keeps its face normal.
vec3 faceNormal() {
    vec3 edge1 = inEyePosition[1] - inEyePosition[0], edge2 = inEyePosition[2] - inEyePosition[0];
    return normalizeScaled(cross(edge1, edge2), vec3(0.0));
}

uint frontOfTriangle() {
    vec4 p0 = gl_in[0].gl_Position, p1 = gl_in[1].gl_Position, p2 = gl_in[2].gl_Position;
    return determinant(mat3(p0.xyw, p1.xyw, p2.xyw)) > 0.0 ? 1u : 0u;
}

// Emits corner i with the triangle's face normal (none: vec3(0)) and facing.
void emitCorner(int i, vec3 face, uint front) {
    eyePosition = inEyePosition[i];
    eyeNormal = face != vec3(0.0) ? face : inEyeNormal[i];
    if (writesTexCoord()) texCoord = inTexCoord[i];
    // Lambert draws no Gouraud colour; the über fragment shader still reads one.
    if (writesGouraud()) gouraudColour = inGouraudColour[i];
    if (writesGouraudBack()) gouraudBack = inGouraudBack[i];
    geometryFrontFacing = front;
    if (SC_FILLED_WIREFRAME == 1) corner = inCorner[i];
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
}

#endif
