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

void main() {
    vec4 P = draw.matrVisuModel * vec4(inPosition, 1.0);
    mat3 matrNormale = transpose(inverse(mat3(draw.matrVisuModel)));
    vec3 N = normalizeOr(matrNormale * inNormal, vec3(0.0, 0.0, 1.0));  // zero mesh normals
    eyePosition = P.xyz;
    eyeNormal = N;
    texCoord = inTexCoord + varsUnif.decalageTexture;  // REPEAT wrapping keeps it seamless
    // Gouraud (E2) lights here, spot included; the other models light per fragment.
    bool gouraud = illuminationModel() == 1;
    gouraudColour = gouraud ? surfaceColour(P.xyz, N) : vec4(0.0);
    gouraudBack = gouraud && LightModel.twoSide ? surfaceColour(P.xyz, -N) : vec4(0.0);
    gl_Position = draw.matrProj * P;
}
