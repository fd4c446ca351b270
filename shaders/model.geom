#version 450
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"
// Lambert (E3): one normal per triangle, the normalised cross product of two edges,
// given to all three vertices.

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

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

void main() {
    // A zero-area triangle (a repeated or collinear corner) has no face normal (0 marks it):
    // each vertex keeps its own. normalizeScaled scales first, so a small triangle, whose
    // |cross|^2 underflows, keeps its face normal.
    vec3 edge1 = inEyePosition[1] - inEyePosition[0], edge2 = inEyePosition[2] - inEyePosition[0];
    vec3 face = normalizeScaled(cross(edge1, edge2), vec3(0.0));
    bool hasFace = face != vec3(0.0);
    vec4 p0 = gl_in[0].gl_Position, p1 = gl_in[1].gl_Position, p2 = gl_in[2].gl_Position;
    uint front = determinant(mat3(p0.xyw, p1.xyw, p2.xyw)) > 0.0 ? 1u : 0u;
    for (int i = 0; i < 3; ++i) {
        eyePosition = inEyePosition[i];
        eyeNormal = hasFace ? face : inEyeNormal[i];
        if (writesTexCoord()) texCoord = inTexCoord[i];
        // Lambert draws no Gouraud colour; the über fragment shader still reads one.
        if (writesGouraud()) gouraudColour = inGouraudColour[i];
        if (writesGouraudBack()) gouraudBack = inGouraudBack[i];
        geometryFrontFacing = front;
        if (SC_FILLED_WIREFRAME == 1) corner = inCorner[i];
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
