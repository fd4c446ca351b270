#version 450
#extension GL_GOOGLE_include_directive : require
#include "blocks.glsl"
// Unlit geometry: the axes and the light marker.

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inColour;
layout(location = 0) out vec3 colour;

void main() {
    colour = inColour;
    gl_Position = draw.matrProj * (draw.matrVisuModel * vec4(inPosition, 1.0));
}
