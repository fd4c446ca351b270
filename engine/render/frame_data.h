// The State packed as the shaders read it: std140 uniform blocks and per-draw matrices. Each
// block keeps the course's fields first and ends with what the CPU derives from them once per
// frame (see shaders/blocks.glsl), so that no fragment recomputes a per-frame constant.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include "scene/camera.h"
#include "scene/state.h"

namespace tp3 {

// std140: vec4 aligned to 16, scalars and bools 4 bytes, a vec3 followed by a float shares a
// slot, a mat3 is three vec4 columns.
struct LightSourceStd140 {
    glm::vec4 ambient, diffuse, specular, position;  // position in eye space
    glm::vec3 spotDirection;                          // eye space
    float spotExponent;
    float spotCutoff, constantAttenuation, linearAttenuation, quadraticAttenuation;
    // derived
    glm::vec3 spotAxis;
    float spotCosCutoff;
    glm::vec3 positionScaled;
    float positionScale;
    float spotCosOuter, spotInvWidth, distanceScale;
    uint32_t hasSpot, attenuationVaries;
    uint32_t pad[3];
};
struct MaterialStd140 {
    glm::vec4 emission, ambient, diffuse, specular;
    float shininess;
    float pad[3];
    // derived
    glm::vec4 ambientProduct, diffuseProduct, specularProduct;
};
struct LightModelStd140 {
    glm::vec4 ambient;
    uint32_t localViewer, twoSide;
    uint32_t pad[2];
    // derived
    glm::vec4 sceneColour;
};
struct VarsUnifStd140 {
    int32_t typeIllumination;
    uint32_t utiliseBlinn, utiliseDirect, afficheNormales;
    int32_t texnumero;
    uint32_t utiliseCouleur;
    int32_t afficheTexelNoir;
    uint32_t pad0;                // std140 aligns the vec2 to 8 bytes
    glm::vec2 decalageTexture;    // the sliding texture's offset (key k)
    uint32_t lambertByDerivatives;
    uint32_t pad1;
};
static_assert(sizeof(LightSourceStd140) == 160);
static_assert(sizeof(MaterialStd140) == 128);
static_assert(sizeof(LightModelStd140) == 48);
static_assert(sizeof(VarsUnifStd140) == 48);

struct UniformBlocks {
    LightSourceStd140 lightSource;
    MaterialStd140 frontMaterial;
    LightModelStd140 lightModel;
    VarsUnifStd140 varsUnif;
};

struct DrawPush {
    glm::mat4 matrVisuModel;
    glm::mat4 matrProj;
};
static_assert(sizeof(DrawPush) == 128);

// The light x material products of the frame (OpenGL's gl_FrontLightProduct and
// gl_FrontLightModelProduct.sceneColor): colours saturated at +-1e9 so that products stay
// finite and never meet 0 as inf x 0; the white material of exercise 6 when textured without
// the material colour; times the attenuation when it does not vary with distance.
struct LightProducts {
    glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
    glm::vec3 scene{0.0f};  // emission + scene ambient x material ambient
    float alpha = 1.0f;     // the material's diffuse alpha, clamped to [0,1]
    bool attenuationVaries = false;  // a linear or quadratic coefficient
};
LightProducts lightProducts(const State& s);

// eyeExtent: a bound on |P|_inf over the lit points in eye space (the model's), so that the
// light's position can be scaled for |toLight|^2 to stay finite.
UniformBlocks packUniforms(const State& s, const FrameMatrices& m, float eyeExtent);

}  // namespace tp3
