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
    const MaterialParameters& mat = s.FrontMaterial;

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

}  // namespace oracle_detail

glm::dvec4 oracleLight(const State& s, const glm::dvec3& pos, const glm::dvec3& n) {
    const glm::dmat4 view(computeMatrices(s).view);
    return oracle_detail::lightPoint(s, oracle_detail::lightFrame(s, view), pos, n);
}

}  // namespace tp3
