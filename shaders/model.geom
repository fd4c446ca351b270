#version 450
#extension GL_GOOGLE_include_directive : require
#include "model_geom.glsl"
// Lambert (E3): one normal per triangle, the normalised cross product of two edges,
// given to all three vertices.

layout(triangle_strip, max_vertices = 3) out;

void main() {
    vec3 face = faceNormal();
    uint front = frontOfTriangle();
    for (int i = 0; i < 3; ++i) emitCorner(i, face, front);
    EndPrimitive();
}
