#version 450
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inTexCoord;

layout(location = 0) out vec3 eyePosition;
layout(location = 1) out vec3 eyeNormal;
layout(location = 2) out vec2 texCoord;
layout(location = 3) out vec4 gouraudColour;
layout(location = 4) out vec4 gouraudBack;  // two-sided: the back side, lit with -N
// Read only after a geometry stage, which writes its own (model.geom); declared here so that
// the stages' interfaces match in every pipeline.
layout(location = 5) flat out uint geometryFrontFacing;
// The filled wireframe's: the corner's barycentric, (1,0,0), (0,1,0) or (0,0,1). Interpolated
// with perspective: over the half pixel that matters it is as linear on the screen as a
// noperspective one (the oracle takes the same), and Mesa 22.3's llvmpipe clipper gives a
// noperspective output of a clipped vertex wrong values (whole triangles near the camera kept).
layout(location = 6) out vec3 corner;

void main() {
    vec4 P = draw.matrVisuModel * vec4(inPosition, 1.0);
    // Every placement is a similarity (a rotation times a uniform scale: camera_test pins it),
    // so the normal matrix, inverse-transpose of mat3(matrVisuModel), is that matrix up to a
    // positive factor, which normalising removes. Zero mesh normals take +z in eye space.
    // (An upload of the CPU's normal matrix instead, as a mat3 in varsUnif, made lavapipe 22.3's
    // vertex stage smash its stack once Gouraud lit with a specular term: avoided.)
    vec3 N = normalizeScaled(mat3(draw.matrVisuModel) * inNormal, vec3(0.0, 0.0, 1.0));
    // Only what the fragment shader of this variant reads is written.
    if (writesSurface()) {
        eyePosition = P.xyz;
        eyeNormal = N;
    }
    if (writesTexCoord()) texCoord = inTexCoord + varsUnif.decalageTexture;  // REPEAT: seamless
    // Gouraud (E2) lights here, spot included; the other models light per fragment.
    if (writesGouraud()) {
        bool gouraud = illuminationModel() == 1;
        gouraudColour = gouraud ? surfaceColour(P.xyz, N) : vec4(0.0);
        if (writesGouraudBack()) gouraudBack = gouraud && twoSided() ? surfaceColour(P.xyz, -N) : vec4(0.0);
    }
    geometryFrontFacing = 1u;
    if (SC_FILLED_WIREFRAME == 1) {
        int k = gl_VertexIndex % 3;  // vertex 3t + k is corner k of triangle t
        corner = vec3(k == 0, k == 1, k == 2);
    }
    gl_Position = draw.matrProj * P;
}
