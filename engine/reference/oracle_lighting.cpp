// The statement's lighting equations (section 7) in double precision, in eye space.
#include <algorithm>
#include <cmath>
#include "reference/oracle.h"
#include "reference/oracle_detail.h"

namespace tp3 {
namespace {

// Guards for the singular points (tests/render/stability_cases.h lists them), the same as shaders/lighting.glsl's, so the GPU and
// the oracle agree on every limit; each says which hard case it serves.

// A state's colour is any finite number: saturated at +-1e9 as the shaders do (they must keep
// light x material x attenuation finite in float).
glm::dvec3 rgb(const glm::vec4& c) { return glm::clamp(glm::dvec3(c.r, c.g, c.b), -1e9, 1e9); }

// v / |v|, or `fallback` where v is zero (a zero spot direction, L = 0 or -O, a point at the eye).
glm::dvec3 normalizeOr(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double len = glm::length(v);
    return len > 0.0 ? v / len : fallback;
}

// x^e for the clamped cosines of the highlight and the spot: 0 where x <= 0 for every e
// (0^0 := 0, the limit of 0^e as e -> 0: shininess 0 is the limit of shininess -> 0), 1 where
// x > 0 and e = 0, and a cosine rounded above 1 counts as 1.
double lobe(double x, double e) {
    if (!(x > 0.0)) return 0.0;
    return e > 0.0 ? std::pow(std::min(x, 1.0), e) : 1.0;
}

// OpenGL style (E5): (cos gamma)^c strictly inside the cone, 0 outside.
double spotOpenGL(double cosGamma, double cosDelta, double exponent) {
    return cosGamma > cosDelta ? lobe(cosGamma, exponent) : 0.0;
}

// Direct3D style (E6): linear ramp from the outer cone (0) to the inner one (1), clamped.
double spotDirect3D(double cosGamma, double cosDelta, double exponent) {
    const double cosInner = cosDelta;
    const double cosOuter = lobe(cosDelta, 1.01 + exponent / 2.0);
    const double width = cosInner - cosOuter;
    // Edges that meet (90 degrees) or closer than float resolution (the shaders' threshold):
    // the 0/0 quotient's limit, a step at delta.
    if (width <= 1e-6) return cosGamma > cosInner ? 1.0 : 0.0;
    return std::clamp((cosGamma - cosOuter) / width, 0.0, 1.0);
}

// Attenuation with distance, fixed-function style. Past 1e15 the distance attenuates as 1e15,
// and a zero denominator (all coefficients 0) is an infinitely bright light, 1e10, as in the
// shaders (where an infinite distance, d^2 and 1/0 must stay finite).
double attenuation(const LightSourceParameters& l, double dist) {
    const double d = std::min(dist, 1e15);
    return 1.0 / std::max(double(l.constantAttenuation) + double(l.linearAttenuation) * d +
                              double(l.quadraticAttenuation) * d * d,
                          1e-10);
}

// The specular dot product of E4: Phong R.O or Blinn B.N (lobe() ignores it where <= 0).
double specularDot(bool blinn, const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& o) {
    // L = -O: no half vector, no highlight.
    if (blinn) return glm::dot(normalizeOr(l + o, glm::dvec3(0.0)), n);
    const glm::dvec3 r = -l - 2.0 * glm::dot(n, -l) * n;  // reflect(-L, N)
    return glm::dot(r, o);
}

}  // namespace

double oracleSpotFactor(const State& s, double cosGamma) {
    const LightSourceParameters& l = s.LightSource;
    if (l.spotCutoff >= 180.0f) return 1.0;
    if (l.spotCutoff <= 0.0f) return 0.0;  // cutoff 0: an empty cone
    // Cutoff 90: exactly 0, as in the shaders (std::cos gives 6e-17, float cos -4e-8).
    const double cosDelta =
        l.spotCutoff == 90.0f ? 0.0 : std::cos(glm::radians(double(l.spotCutoff)));
    return s.varsUnif.utiliseDirect ? spotDirect3D(cosGamma, cosDelta, l.spotExponent)
                                    : spotOpenGL(cosGamma, cosDelta, l.spotExponent);
}

namespace oracle_detail {

// The view applies to the light as to the scene; the camera never turns, but use it whole.
LightFrame lightFrame(const State& s, const glm::dmat4& view) {
    LightFrame f;
    f.position = glm::dvec3(view * glm::dvec4(s.LightSource.position));
    // A zero spot direction has no axis: 0, so that every point is 90 degrees off it.
    f.spotDirection =
        normalizeOr(glm::dmat3(view) * glm::dvec3(s.LightSource.spotDirection), glm::dvec3(0.0));
    return f;
}

glm::dvec4 lightPoint(const State& s, const LightFrame& frame, const glm::dvec3& pos,
                      const glm::dvec3& n) {
    const LightSourceParameters& light = s.LightSource;
    MaterialParameters mat = s.FrontMaterial;
    // Exercise 6: textured without the material colour, the texel is lit as a white material.
    if (s.varsUnif.texnumero != TextureNone && !s.varsUnif.utiliseCouleur)
        mat.ambient = mat.diffuse = glm::vec4(1, 1, 1, mat.diffuse.a);

    const glm::dvec3 toLight = frame.position - pos;
    const double dist = glm::length(toLight);
    // The light exactly at the point: no direction, L := 0 (no diffuse, no highlight, 90
    // degrees off the spot axis).
    const glm::dvec3 l = normalizeOr(toLight, glm::dvec3(0.0));
    // A point at the eye: the non-local direction.
    const glm::dvec3 o =
        s.LightModel.localViewer ? normalizeOr(-pos, glm::dvec3(0, 0, 1)) : glm::dvec3(0, 0, 1);

    const double nDotL = glm::dot(n, l);
    const double diffuse = std::max(nDotL, 0.0);
    // No highlight on a surface facing away from the light (fixed-function convention).
    const double specular =
        nDotL > 0.0 ? lobe(specularDot(s.varsUnif.utiliseBlinn, n, l, o), mat.shininess) : 0.0;
    const double spot = oracleSpotFactor(s, glm::dot(-l, frame.spotDirection));

    // The spot factor scales the whole light contribution, its ambient part included.
    const glm::dvec3 fromLight = rgb(light.ambient) * rgb(mat.ambient) +
                                 rgb(light.diffuse) * rgb(mat.diffuse) * diffuse +
                                 rgb(light.specular) * rgb(mat.specular) * specular;
    const glm::dvec3 color = rgb(mat.emission) + rgb(s.LightModel.ambient) * rgb(mat.ambient) +
                             spot * attenuation(light, dist) * fromLight;
    return glm::clamp(glm::dvec4(color, mat.diffuse.a), 0.0, 1.0);
}

glm::dvec4 sampleBilinear(const ImageRGBA8& image, const glm::dvec2& uv) {
    auto texel = [&](long i, long j) {
        const long w = image.width, h = image.height;
        const long x = ((i % w) + w) % w, y = ((j % h) + h) % h;  // REPEAT
        const uint8_t* p = &image.rgba[size_t(y * w + x) * 4];
        return glm::dvec4(p[0], p[1], p[2], p[3]) / 255.0;
    };
    const double u = uv.x * image.width - 0.5, v = uv.y * image.height - 0.5;
    const double fu = std::floor(u), fv = std::floor(v);
    const double a = u - fu, b = v - fv;
    const long i = long(fu), j = long(fv);
    return glm::mix(glm::mix(texel(i, j), texel(i + 1, j), a),
                    glm::mix(texel(i, j + 1), texel(i + 1, j + 1), a), b);
}

glm::dvec4 sampleTrilinear(const std::vector<ImageRGBA8>& mips, const glm::dvec2& uv, double lambda) {
    if (lambda <= 0.0 || mips.size() == 1) return sampleBilinear(mips[0], uv);  // magnification
    const double d = std::min(lambda, double(mips.size() - 1));
    const size_t lower = size_t(std::floor(d));
    const double frac = d - double(lower);
    const glm::dvec4 a = sampleBilinear(mips[lower], uv);
    if (frac == 0.0) return a;
    return glm::mix(a, sampleBilinear(mips[lower + 1], uv), frac);
}

// A texel is black when r, g and b are all below about 0.1: 1 for pure black, 0 from 0.1 up,
// smooth (smoothstep) between.
double blackness(const glm::dvec4& texel) {
    const double m = std::max({texel.r, texel.g, texel.b});
    const double t = std::clamp(m / 0.1, 0.0, 1.0);
    return 1.0 - t * t * (3.0 - 2.0 * t);
}

glm::dvec4 applyTexture(const State& s, const glm::dvec4& lit, const glm::dvec4& texel) {
    const double k = blackness(texel);
    const glm::dvec3 t(texel);
    switch (s.varsUnif.afficheTexelNoir) {
        case BlackTexelHalf:  // black texels show half the lit colour
            return glm::dvec4(glm::dvec3(lit) * glm::mix(t, glm::dvec3(0.5), k), lit.a);
        case BlackTexelTransparent:
            return glm::dvec4(glm::dvec3(lit) * t, lit.a * (1.0 - k));
        default:
            return glm::dvec4(glm::dvec3(lit) * t, lit.a);
    }
}

}  // namespace oracle_detail

glm::dvec4 oracleLight(const State& s, const glm::dvec3& pos, const glm::dvec3& n) {
    const glm::dmat4 view(computeMatrices(s).view);
    return oracle_detail::lightPoint(s, oracle_detail::lightFrame(s, view), pos, n);
}

}  // namespace tp3
