// The four uniform blocks of the course (std140, original names and fields first), the
// texture, and the per-draw matrices. Declared once; every stage includes this file.
#ifndef TP3_BLOCKS_GLSL
#define TP3_BLOCKS_GLSL

// Each block ends with what the CPU derives from it once per frame (engine/render/frame_data.cpp),
// as OpenGL's fixed function did (gl_LightSource[].spotCosCutoff, gl_FrontLightProduct,
// gl_FrontLightModelProduct.sceneColor), so that a fragment computes only what depends on it.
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
    // derived:
    vec3 spotAxis;         // spotDirection normalised, or 0 where it has none
    float spotCosCutoff;   // cos(spotCutoff): exactly 0 at 90 degrees, 2 (an empty cone) at 0
    vec3 positionScaled;   // position.xyz * positionScale
    float positionScale;   // 1 / max(1, |position|_inf): |toLight|^2 stays finite
    float spotCosOuter;    // Direct3D: the outer cone, (cos cutoff)^(1.01 + c/2)
    float spotInvWidth;    // Direct3D: 1 / (cos inner - cos outer), 0 where they meet (a step)
    float distanceScale;   // 1 / positionScale: |toLight| = |u| * distanceScale
    bool hasSpot;          // spotCutoff < 180
    bool attenuationVaries;  // linear or quadratic; otherwise the products hold 1/constant
} LightSource[1];

layout(std140, set = 0, binding = 1) uniform MaterialParameters {
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
    // derived: light x material, colours saturated at +-1e9, times 1/constantAttenuation when
    // the attenuation does not vary; white material when textured without its colour (E6).
    vec4 ambientProduct;
    vec4 diffuseProduct;   // .a: the material's diffuse alpha, clamped to [0,1]
    vec4 specularProduct;
} FrontMaterial;

layout(std140, set = 0, binding = 2) uniform LightModelParameters {
    vec4 ambient;
    bool localViewer;
    bool twoSide;
    // derived: emission + ambient x material ambient
    vec4 sceneColour;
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
    // ours: Lambert's face normal from the screen derivatives of the position, not a geometry
    // stage (State.lambertByDerivatives, or a device without geometry shaders)
    bool lambertByDerivatives;
} varsUnif;

layout(set = 0, binding = 4) uniform sampler2D laTexture;

// Per draw: 128 bytes, the size every device guarantees. A full-screen pass that pushes
// something else (exact.frag, lens.frag) defines TP3_OWN_PUSH_CONSTANTS first.
#ifndef TP3_OWN_PUSH_CONSTANTS
layout(push_constant) uniform DrawMatrices {
    mat4 matrVisuModel;  // view * model
    mat4 matrProj;
} draw;
#endif

// Each choice is read in exactly one place. A specialization constant of -1 (the default: the
// über shader of the statement's section 3.2) reads the uniform; a specialized pipeline sets it
// to the value, and the compiler folds the branches away. 0..5 are the statement's switches,
// 6..11 what the scene's constants make trivial (engine/render/effects.h).
layout(constant_id = 0) const int SC_ILLUMINATION = -1;  // 0 Lambert, 1 Gouraud, 2 Phong
layout(constant_id = 1) const int SC_BLINN = -1;         // 0 Phong, 1 Blinn
layout(constant_id = 2) const int SC_DIRECT3D = -1;      // 0 OpenGL spot, 1 Direct3D spot
layout(constant_id = 3) const int SC_NORMALS = -1;       // 1 normals as colour
layout(constant_id = 4) const int SC_TEXTURED = -1;      // 1 a texture is fetched
layout(constant_id = 5) const int SC_BLACK_TEXEL = -1;   // 0 black, 1 half, 2 transparent
layout(constant_id = 6) const int SC_SPOT = -1;          // 0 a point light (cutoff 180)
layout(constant_id = 7) const int SC_ATTENUATION = -1;   // 0 constant (in the products)
layout(constant_id = 8) const int SC_SPECULAR = -1;      // 0 a zero specular product
layout(constant_id = 9) const int SC_LOCAL_VIEWER = -1;  // 1 local viewer
layout(constant_id = 10) const int SC_TWO_SIDE = -1;     // 1 two-sided lighting
layout(constant_id = 11) const int SC_SCENE_COLOUR = -1; // 0 no emission nor scene ambient
layout(constant_id = 12) const int SC_LAMBERT_DERIVATIVES = -1;  // 1 face normal from dFdx/dFdy
// Not an effect: 0 compiles the numerical guards out, for the benchmark that prices them.
layout(constant_id = 13) const int SC_GUARDS = -1;
// Not an effect: 1 in every pipeline with model.geom, whose fragment stage then takes the facing
// from it rather than from gl_FrontFacing. (14 is model.frag's SC_LAYER.) Mesa 22.3's llvmpipe
// draws wrong vertices for a geometry stage in polygon mode LINE when the fragment shader reads
// gl_FrontFacing (README, "Soak"; tests/render/wireframe_test.cpp).
layout(constant_id = 15) const int SC_GEOMETRY_FACING = 0;
// Not an effect: 1 in the wireframe pipelines drawn filled (engine/render/wireframe.h), whose
// mesh is its triangles' corners one after another: the vertex stage gives each corner its
// barycentric, and the fragment stage keeps only the fragments near an edge (surface.glsl).
// (16 is exact.frag's SC_SHAPE.)
layout(constant_id = 17) const int SC_FILLED_WIREFRAME = 0;
// Not an effect: 1 in the wireframe pipelines whose edges are lines made by model_lines.geom
// with Lambert's face normal (the key's geometry-stage Lambert); 0 each vertex's own normal.
layout(constant_id = 18) const int SC_LINE_FACE_NORMAL = 0;

int illuminationModel() { return SC_ILLUMINATION >= 0 ? SC_ILLUMINATION : varsUnif.typeIllumination; }
bool blinnSpecular() { return SC_BLINN >= 0 ? SC_BLINN == 1 : varsUnif.utiliseBlinn; }
bool direct3DSpot() { return SC_DIRECT3D >= 0 ? SC_DIRECT3D == 1 : varsUnif.utiliseDirect; }
bool normalsAsColour() { return SC_NORMALS >= 0 ? SC_NORMALS == 1 : varsUnif.afficheNormales; }
bool textured() { return SC_TEXTURED >= 0 ? SC_TEXTURED == 1 : varsUnif.texnumero != 0; }
int blackTexelMode() { return SC_BLACK_TEXEL >= 0 ? SC_BLACK_TEXEL : varsUnif.afficheTexelNoir; }
bool spotLight() { return SC_SPOT >= 0 ? SC_SPOT == 1 : LightSource[0].hasSpot; }
bool attenuationVaries() {
    return SC_ATTENUATION >= 0 ? SC_ATTENUATION == 1 : LightSource[0].attenuationVaries;
}
bool localViewer() { return SC_LOCAL_VIEWER >= 0 ? SC_LOCAL_VIEWER == 1 : LightModel.localViewer; }
bool lambertByDerivatives() {
    return SC_LAMBERT_DERIVATIVES >= 0 ? SC_LAMBERT_DERIVATIVES == 1 : varsUnif.lambertByDerivatives;
}
bool twoSided() { return SC_TWO_SIDE >= 0 ? SC_TWO_SIDE == 1 : LightModel.twoSide; }
// The über shader adds these terms whatever they hold: a zero product adds exactly nothing.
bool specularTerm() { return SC_SPECULAR != 0; }
bool sceneColourTerm() { return SC_SCENE_COLOUR != 0; }
bool guarded() { return SC_GUARDS != 0; }

// What a stage must write for the fragment shader: only what the variant reads (über: all).
bool writesTexCoord() { return SC_TEXTURED != 0 && SC_NORMALS != 1; }
bool writesGouraud() { return SC_ILLUMINATION < 0 || SC_ILLUMINATION == 1; }
bool writesGouraudBack() { return writesGouraud() && SC_TWO_SIDE != 0; }
bool writesSurface() { return SC_ILLUMINATION != 1; }  // eye position and normal

#endif
