#version 450
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) in vec3 eyePosition;
layout(location = 1) in vec3 eyeNormal;
layout(location = 2) in vec2 texCoord;
layout(location = 3) in vec4 gouraudColour;

layout(location = 0) out vec4 outColour;

void main() {
    if (illuminationModel() == 1) {
        outColour = gouraudColour;
    } else {
        // Phong (E1) renormalises the interpolated normal; Lambert's is constant per face.
        outColour = surfaceColour(eyePosition, normalize(eyeNormal));
    }
}
