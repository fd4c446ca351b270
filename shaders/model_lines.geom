#version 450
#extension GL_GOOGLE_include_directive : require
#include "model_geom.glsl"
// The wireframe as lines made here (render/wireframe.h, GeometryLines): each triangle's three
// edges, v0 v1 v2 v0, with the triangle's own attributes, what polygon mode LINE draws (shared
// edges twice), in a pipeline whose polygon mode is FILL: llvmpipe then rasterizes them as
// lines through its JIT'd setup rather than sending each triangle through its draw module's
// unfilled stage. The facing is the triangle's (a line has none: gl_FrontFacing is true on it);
// Lambert (SC_LINE_FACE_NORMAL) gives the edges the triangle's face normal, as model.geom does.
// The cull mode has no effect on lines: the renderer draws such a wireframe in passes that
// cull nothing (renderer.cpp).

layout(line_strip, max_vertices = 4) out;

void main() {
    vec3 face = SC_LINE_FACE_NORMAL == 1 ? faceNormal() : vec3(0.0);
    uint front = frontOfTriangle();
    emitCorner(0, face, front);
    emitCorner(1, face, front);
    emitCorner(2, face, front);
    emitCorner(0, face, front);
    EndPrimitive();
}
