// The State packed as the shaders read it: std140 uniform blocks and per-draw matrices.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include "scene/camera.h"
#include "scene/state.h"

namespace tp3 {

// std140: vec4 aligned to 16, scalars and bools 4 bytes, a vec3 followed by a float shares a slot.
struct LightSourceStd140 {
    glm::vec4 ambient, diffuse, specular, position;  // position in eye space
    glm::vec3 spotDirection;                          // eye space
    float spotExponent;
    float spotCutoff, constantAttenuation, linearAttenuation, quadraticAttenuation;
};
struct MaterialStd140 {
    glm::vec4 emission, ambient, diffuse, specular;
    float shininess;
    float pad[3];
};
struct LightModelStd140 {
    glm::vec4 ambient;
    uint32_t localViewer, twoSide;
    uint32_t pad[2];
};
struct VarsUnifStd140 {
    int32_t typeIllumination;
    uint32_t utiliseBlinn, utiliseDirect, afficheNormales;
    int32_t texnumero;
    uint32_t utiliseCouleur;
    int32_t afficheTexelNoir;
    uint32_t pad0;                // std140 aligns the vec2 to 8 bytes
    glm::vec2 decalageTexture;    // the sliding texture's offset (key k)
    uint32_t pad1[2];
};
static_assert(sizeof(LightSourceStd140) == 96);
static_assert(sizeof(MaterialStd140) == 80);
static_assert(sizeof(LightModelStd140) == 32);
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

UniformBlocks packUniforms(const State& s, const FrameMatrices& m);

}  // namespace tp3
