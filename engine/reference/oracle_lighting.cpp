// The statement's lighting equations (section 7) in double precision, in eye space.
#include <algorithm>
#include <cmath>
#include "reference/oracle.h"
#include "reference/oracle_detail.h"

namespace tp3 {
namespace {

glm::dvec3 rgb(const glm::vec4& c) { return glm::dvec3(c.r, c.g, c.b); }

// GLSL pow is undefined for pow(0, 0); the oracle defines it as the limit 1.
double safePow(double base, double exponent) {
    if (exponent == 0.0) return 1.0;
    if (base <= 0.0) return 0.0;
    return std::pow(base, exponent);
}

// OpenGL style (E5): (cos gamma)^c strictly inside the cone, 0 outside.
double spotOpenGL(double cosGamma, double cosDelta, double exponent) {
    return cosGamma > cosDelta ? safePow(cosGamma, exponent) : 0.0;
}

// Direct3D style (E6): linear ramp from the outer cone (0) to the inner one (1), clamped.
double spotDirect3D(double cosGamma, double cosDelta, double exponent) {
    const double cosInner = cosDelta;
    // cutoff is at most 90 degrees, so cosDelta >= 0; the max keeps pow real if it is not.
    const double cosOuter = std::pow(std::max(cosDelta, 0.0), 1.01 + exponent / 2.0);
    const double width = cosInner - cosOuter;
    // Equal edges (cutoff 0 or 90): the quotient is 0/0, use its step limit.
    if (width <= 1e-12) return cosGamma >= cosInner ? 1.0 : 0.0;
    return std::clamp((cosGamma - cosOuter) / width, 0.0, 1.0);
}

// Attenuation with distance, fixed-function style.
double attenuation(const LightSourceParameters& l, double dist) {
    return 1.0 / (double(l.constantAttenuation) + double(l.linearAttenuation) * dist +
                  double(l.quadraticAttenuation) * dist * dist);
}

// The specular dot product of E4: Phong R.O or Blinn B.N, clamped at 0.
double specularDot(bool blinn, const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& o) {
    if (blinn) {
        const glm::dvec3 b = glm::normalize(l + o);
        return std::max(glm::dot(b, n), 0.0);
    }
    const glm::dvec3 r = -l - 2.0 * glm::dot(n, -l) * n;  // reflect(-L, N)
    return std::max(glm::dot(r, o), 0.0);
}

}  // namespace

double oracleSpotFactor(const State& s, double cosGamma) {
    const LightSourceParameters& l = s.LightSource;
    if (l.spotCutoff >= 180.0f) return 1.0;
    const double cosDelta = std::cos(glm::radians(double(l.spotCutoff)));
    return s.varsUnif.utiliseDirect ? spotDirect3D(cosGamma, cosDelta, l.spotExponent)
                                    : spotOpenGL(cosGamma, cosDelta, l.spotExponent);
}

namespace oracle_detail {

// The view applies to the light as to the scene; the camera never turns, but use it whole.
LightFrame lightFrame(const State& s, const glm::dmat4& view) {
    LightFrame f;
    f.position = glm::dvec3(view * glm::dvec4(s.LightSource.position));
    f.spotDirection = glm::normalize(glm::dmat3(view) * glm::dvec3(s.LightSource.spotDirection));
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
    const glm::dvec3 l = toLight / dist;
    const glm::dvec3 o = s.LightModel.localViewer ? glm::normalize(-pos) : glm::dvec3(0, 0, 1);

    const double nDotL = glm::dot(n, l);
    const double diffuse = std::max(nDotL, 0.0);
    // No highlight on a surface facing away from the light (fixed-function convention).
    const double specular =
        nDotL > 0.0 ? safePow(specularDot(s.varsUnif.utiliseBlinn, n, l, o), mat.shininess) : 0.0;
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
