#version 450
#extension GL_GOOGLE_include_directive : require
#include "blocks.glsl"
// Lambert (E3): one normal per triangle, the normalised cross product of two edges,
// given to all three vertices.

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

layout(location = 0) in vec3 inEyePosition[];
layout(location = 1) in vec3 inEyeNormal[];
layout(location = 2) in vec2 inTexCoord[];
layout(location = 3) in vec4 inGouraudColour[];

layout(location = 0) out vec3 eyePosition;
layout(location = 1) out vec3 eyeNormal;
layout(location = 2) out vec2 texCoord;
layout(location = 3) out vec4 gouraudColour;

void main() {
    vec3 faceNormal = cross(inEyePosition[1] - inEyePosition[0], inEyePosition[2] - inEyePosition[0]);
    float len = length(faceNormal);
    for (int i = 0; i < 3; ++i) {
        eyePosition = inEyePosition[i];
        // A degenerate triangle has no face normal: keep the vertex one rather than a NaN.
        eyeNormal = len > 0.0 ? faceNormal / len : inEyeNormal[i];
        texCoord = inTexCoord[i];
        gouraudColour = inGouraudColour[i];
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
