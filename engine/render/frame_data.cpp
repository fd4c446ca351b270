#include "render/frame_data.h"
#include <algorithm>
#include <cmath>

namespace tp3 {
namespace {

// A colour of a state file is any finite number: saturated at +-1e9, as in the oracle.
glm::vec3 colourOf(const glm::vec4& c) { return glm::clamp(glm::vec3(c), glm::vec3(-1e9f), glm::vec3(1e9f)); }

// x^e as the shaders' lobe() (a clamped cosine to a non-negative power), in double.
double lobe(double x, double e) {
    if (!(x > 0.0)) return 0.0;
    return e > 0.0 ? std::pow(std::min(x, 1.0), e) : 1.0;
}

// The spot's cone, once per frame (OpenGL's spotCosCutoff, Direct3D's outer cone and the
// reciprocal of the ramp's width).
void packSpot(const LightSourceParameters& l, LightSourceStd140& out) {
    out.hasSpot = l.spotCutoff < 180.0f;
    // Cutoff 0: an empty cone, no cosine passes 2. Cutoff 90: exactly 0 (float cos gives
    // -4e-8, which would light the points at 90 degrees).
    const double cosDelta = l.spotCutoff <= 0.0f    ? 2.0
                            : l.spotCutoff == 90.0f ? 0.0
                                                    : std::cos(double(l.spotCutoff) * M_PI / 180.0);
    out.spotCosCutoff = float(cosDelta);
    // Direct3D: linear from (cos delta)^(1.01 + c/2) up to delta. Edges that meet (90 degrees,
    // cutoff 0) or closer than float resolution (c = 0 under a degree): a step (width 0).
    const double cosOuter = lobe(cosDelta, 1.01 + double(l.spotExponent) / 2.0);
    const double width = cosDelta - cosOuter;
    out.spotCosOuter = float(cosOuter);
    out.spotInvWidth = l.spotCutoff > 0.0f && width > 1e-6 ? float(1.0 / width) : 0.0f;
}

// v / |v| in double, or 0 where v has no direction (a zero spot direction has no axis).
glm::vec3 axisOf(const glm::vec3& v) {
    const glm::dvec3 d(v);
    const double len = glm::length(d);
    return len > 0.0 && std::isfinite(len) ? glm::vec3(d / len) : glm::vec3(0.0f);
}

}  // namespace

LightProducts lightProducts(const State& s) {
    const LightSourceParameters& L = s.LightSource;
    const MaterialParameters& M = s.FrontMaterial;
    // Textured without the material colour (exercise 6): the texel is lit as a white material.
    const bool white = s.varsUnif.texnumero != TextureNone && !s.varsUnif.utiliseCouleur;
    const glm::vec3 ambient = white ? glm::vec3(1.0f) : colourOf(M.ambient);
    const glm::vec3 diffuse = white ? glm::vec3(1.0f) : colourOf(M.diffuse);
    LightProducts p;
    p.attenuationVaries = L.linearAttenuation != 0.0f || L.quadraticAttenuation != 0.0f;
    // A constant attenuation of 0 is an infinitely bright light: 1e10, so that 0 x att stays 0.
    const float att = p.attenuationVaries ? 1.0f : 1.0f / std::max(L.constantAttenuation, 1e-10f);
    p.ambient = colourOf(L.ambient) * ambient * att;
    p.diffuse = colourOf(L.diffuse) * diffuse * att;
    p.specular = colourOf(L.specular) * colourOf(M.specular) * att;
    p.scene = colourOf(M.emission) + colourOf(s.LightModel.ambient) * ambient;
    p.alpha = std::clamp(M.diffuse.a, 0.0f, 1.0f);
    return p;
}

UniformBlocks packUniforms(const State& s, const FrameMatrices& m, float eyeExtent) {
    UniformBlocks u{};
    const auto& L = s.LightSource;
    // The shaders light in eye space; the view never rotates, but transform properly anyway.
    const glm::vec4 position = m.view * L.position;
    const glm::vec3 direction = glm::mat3(m.view) * L.spotDirection;
    LightSourceStd140& ls = u.lightSource;
    ls = {L.ambient, L.diffuse, L.specular, position, direction, L.spotExponent, L.spotCutoff,
          L.constantAttenuation, L.linearAttenuation, L.quadraticAttenuation};
    ls.spotAxis = axisOf(direction);
    packSpot(L, ls);
    // |toLight|^2 overflows past 1e19: beyond 1e15 (light or scene), toLight is computed
    // scaled down so that its largest component is about 1e15. Below, the scale is exactly 1.
    const glm::vec3 a = glm::abs(glm::vec3(position));
    const double extent = std::max({double(a.x), double(a.y), double(a.z), double(eyeExtent)});
    const double scale = extent > 1e15 ? 1e15 / extent : 1.0;
    ls.positionScaled = glm::vec3(glm::dvec3(position) * scale);
    ls.positionScale = float(scale);
    ls.distanceScale = float(1.0 / scale);

    const LightProducts p = lightProducts(s);
    ls.attenuationVaries = p.attenuationVaries;
    const auto& M = s.FrontMaterial;
    u.frontMaterial = {M.emission, M.ambient, M.diffuse, M.specular, M.shininess, {},
                       glm::vec4(p.ambient, 0.0f), glm::vec4(p.diffuse, p.alpha),
                       glm::vec4(p.specular, 0.0f)};
    u.lightModel = {s.LightModel.ambient, s.LightModel.localViewer, s.LightModel.twoSide, {},
                    glm::vec4(p.scene, 0.0f)};
    const auto& V = s.varsUnif;
    u.varsUnif = {V.typeIllumination, V.utiliseBlinn, V.utiliseDirect, V.afficheNormales,
                  V.texnumero, V.utiliseCouleur, V.afficheTexelNoir, 0, textureOffset(s),
                  s.lambertByDerivatives, 0};
    return u;
}

}  // namespace tp3
