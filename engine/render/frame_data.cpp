#include "render/frame_data.h"

namespace tp3 {

UniformBlocks packUniforms(const State& s, const FrameMatrices& m) {
    UniformBlocks u{};
    const auto& L = s.LightSource;
    // The shaders light in eye space; the view never rotates, but transform properly anyway.
    u.lightSource = {L.ambient, L.diffuse, L.specular, m.view * L.position,
                     glm::mat3(m.view) * L.spotDirection, L.spotExponent,
                     L.spotCutoff, L.constantAttenuation, L.linearAttenuation,
                     L.quadraticAttenuation};
    const auto& M = s.FrontMaterial;
    u.frontMaterial = {M.emission, M.ambient, M.diffuse, M.specular, M.shininess, {}};
    u.lightModel = {s.LightModel.ambient, s.LightModel.localViewer, s.LightModel.twoSide, {}};
    const auto& V = s.varsUnif;
    u.varsUnif = {V.typeIllumination, V.utiliseBlinn, V.utiliseDirect, V.afficheNormales,
                  V.texnumero, V.utiliseCouleur, V.afficheTexelNoir, 0, textureOffset(s), {}};
    return u;
}

}  // namespace tp3
