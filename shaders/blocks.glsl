// The four uniform blocks of the course (std140, original names), the texture, and the
// per-draw matrices. Declared once; every stage includes this file.
#ifndef TP3_BLOCKS_GLSL
#define TP3_BLOCKS_GLSL

layout(std140, set = 0, binding = 0) uniform LightSourceParameters {
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 position;       // eye space (the CPU applies the view matrix)
    vec3 spotDirection;  // eye space
    float spotExponent;
    float spotCutoff;    // degrees, [0,90] or 180
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource[1];

layout(std140, set = 0, binding = 1) uniform MaterialParameters {
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
} FrontMaterial;

layout(std140, set = 0, binding = 2) uniform LightModelParameters {
    vec4 ambient;
    bool localViewer;
    bool twoSide;
} LightModel;

layout(std140, set = 0, binding = 3) uniform varsUnifBlock {
    int typeIllumination;  // 0 Lambert, 1 Gouraud, 2 Phong
    bool utiliseBlinn;
    bool utiliseDirect;
    bool afficheNormales;
    int texnumero;         // 0 none, 1 dice, 2 checkerboard
    bool utiliseCouleur;
    int afficheTexelNoir;  // 0 black, 1 half-coloured, 2 transparent
    vec2 decalageTexture;  // the sliding texture's offset at this frame (key k, report Q2)
} varsUnif;

layout(set = 0, binding = 4) uniform sampler2D laTexture;

// Per draw: 128 bytes, the size every device guarantees.
layout(push_constant) uniform DrawMatrices {
    mat4 matrVisuModel;  // view * model
    mat4 matrProj;
} draw;

// Each model choice is read in exactly one place. A specialization constant of -1 (the
// default: the über shader of the statement's section 3.2) reads the uniform; a specialized
// pipeline sets it to the value, and the compiler folds the branches away.
layout(constant_id = 0) const int SC_ILLUMINATION = -1;  // 0 Lambert, 1 Gouraud, 2 Phong
layout(constant_id = 1) const int SC_BLINN = -1;         // 0 Phong, 1 Blinn
layout(constant_id = 2) const int SC_DIRECT3D = -1;      // 0 OpenGL spot, 1 Direct3D spot
layout(constant_id = 3) const int SC_NORMALS = -1;       // 1 normals as colour
layout(constant_id = 4) const int SC_TEXTURED = -1;      // 1 a texture is fetched
layout(constant_id = 5) const int SC_COLOUR = -1;        // 1 the material colour is used
layout(constant_id = 6) const int SC_BLACK_TEXEL = -1;   // 0 black, 1 half, 2 transparent

int illuminationModel() { return SC_ILLUMINATION >= 0 ? SC_ILLUMINATION : varsUnif.typeIllumination; }
bool blinnSpecular() { return SC_BLINN >= 0 ? SC_BLINN == 1 : varsUnif.utiliseBlinn; }
bool direct3DSpot() { return SC_DIRECT3D >= 0 ? SC_DIRECT3D == 1 : varsUnif.utiliseDirect; }
bool normalsAsColour() { return SC_NORMALS >= 0 ? SC_NORMALS == 1 : varsUnif.afficheNormales; }
bool textured() { return SC_TEXTURED >= 0 ? SC_TEXTURED == 1 : varsUnif.texnumero != 0; }
bool materialColour() {
    return (SC_COLOUR >= 0 ? SC_COLOUR == 1 : varsUnif.utiliseCouleur) || !textured();
}
int blackTexelMode() { return SC_BLACK_TEXEL >= 0 ? SC_BLACK_TEXEL : varsUnif.afficheTexelNoir; }

#endif
