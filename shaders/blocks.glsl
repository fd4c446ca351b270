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

// Each model choice is read in exactly one place, so a later variant can fold it.
int illuminationModel() { return varsUnif.typeIllumination; }
bool blinnSpecular() { return varsUnif.utiliseBlinn; }
bool direct3DSpot() { return varsUnif.utiliseDirect; }
bool normalsAsColour() { return varsUnif.afficheNormales; }
bool textured() { return varsUnif.texnumero != 0; }
bool materialColour() { return varsUnif.utiliseCouleur || !textured(); }
int blackTexelMode() { return varsUnif.afficheTexelNoir; }

#endif
