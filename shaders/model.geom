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

layout(location = 0) out vec3 eyePosition;
layout(location = 1) out vec3 eyeNormal;
layout(location = 2) out vec2 texCoord;
layout(location = 3) out vec4 gouraudColour;
layout(location = 4) out vec4 gouraudBack;

void main() {
    // A zero-area triangle (a repeated or collinear corner) has no face normal (0 marks it):
    // each vertex keeps its own. normalizeScaled scales first, so a small triangle, whose
    // |cross|^2 underflows, keeps its face normal.
    vec3 edge1 = inEyePosition[1] - inEyePosition[0], edge2 = inEyePosition[2] - inEyePosition[0];
    vec3 face = normalizeScaled(cross(edge1, edge2), vec3(0.0));
    bool hasFace = face != vec3(0.0);
    for (int i = 0; i < 3; ++i) {
        eyePosition = inEyePosition[i];
        eyeNormal = hasFace ? face : inEyeNormal[i];
        if (writesTexCoord()) texCoord = inTexCoord[i];
        // Lambert draws no Gouraud colour; the über fragment shader still reads one.
        if (writesGouraud()) gouraudColour = inGouraudColour[i];
        if (writesGouraudBack()) gouraudBack = inGouraudBack[i];
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
