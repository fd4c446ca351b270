// CPU double-precision oracle: the statement's lighting equations, rasterized the way the GPU
// must (Vulkan rules), written independently of the shaders.
#pragma once
#include <cstdint>
#include <vector>
#include <glm/glm.hpp>
#include "io/image.h"
#include "scene/camera.h"
#include "scene/mesh.h"
#include "scene/state.h"

namespace tp3 {

struct OracleImage {
    int width = 0, height = 0;
    std::vector<glm::dvec4> color;  // row 0 is the top row, RGBA in [0,1]
    std::vector<uint8_t> covered;   // 1 where a triangle of the mesh is the front-most surface
    std::vector<uint8_t> edge;      // 1 where coverage or the front-most surface changes within one pixel
    // With OracleOptions' sampler precision (else empty): per pixel, the least and the most
    // each channel may be.
    std::vector<glm::dvec4> low, high;

    // Diagnostics, same layout (index y * width + x). Meaningful only where covered is 1.
    std::vector<int32_t> triangle;     // front-most mesh triangle (index into indices / 3), -1 if none
    std::vector<double> depth;         // window depth in [0,1] (1 where nothing was drawn)
    std::vector<glm::dvec3> position;  // eye-space position, perspective-correctly interpolated
    std::vector<glm::dvec3> normal;    // eye-space unit normal used for lighting (Gouraud: the
                                       // renormalised interpolated vertex normal, for information)
    std::vector<uint16_t> fragments;   // fragments generated before the depth test (all triangles;
                                       // the composited wireframe: those it keeps)
};

enum class OracleCull { None, Front, Back };  // Back: draw only front faces (CCW on screen)

struct OracleOptions {
    // The state's texture as the GPU samples it (row 0 at t = 0, see flipRows) with its mip
    // chain (buildMipChain); needed when varsUnif.texnumero is not 0. Sampled as Vulkan's
    // trilinear filter does, with the level of detail from the analytic screen derivatives of
    // the texture coordinates (no anisotropy: lavapipe's anisotropic filter is not modelled).
    const std::vector<ImageRGBA8>* texture = nullptr;
    OracleCull cull = OracleCull::None;
    // renderOracleComposited: also the range of colours a sampler of this precision may give
    // (VkPhysicalDeviceLimits subTexelPrecisionBits and mipmapPrecisionBits; lavapipe: 8 and
    // 4): sample positions moved by up to 1/2^subTexelBits texel, levels of detail by up to
    // 1/2^mipmapBits, and the scale factor taken from the derivatives' largest component
    // instead of their length (the specification's allowed approximation, llvmpipe's), and
    // the filtered texel 1/255 off (8-bit filtering). 0: not computed. The blackness ramp of transparent texels turns those
    // 1/255 into tens of 255ths, so a comparison there needs the range.
    int subTexelBits = 0, mipmapBits = 0;
};

// Renders the State's model (background + mesh only: no axes, no light marker). Colours are
// not blended: where texels are transparent, alpha says how much of what is behind shows.
// Edge mask rule (a pixel is an edge if any holds):
//  1. one of its 8 neighbours differs in coverage;
//  2. it and a covered 8-neighbour show different triangles that share no vertex position
//     (an occlusion boundary: the surfaces are not connected there), or that do share one but
//     whose depths differ by more than 4x the sum of both triangles' per-pixel depth slopes;
//  3. its sample lies within 1/128 pixel of an edge of its own front-most triangle (float
//     rounding on the GPU may give the sample to the neighbouring triangle);
//  4. another triangle not connected to the front-most one covers the sample at a depth within
//     1e-6 of it (a depth-test tie the GPU may resolve the other way).
// The state's wireframe is not modelled here (see renderOracleComposited).
OracleImage renderOracle(const State& s, const Mesh& mesh, const OracleOptions& options = {});

// Transparent texels as the renderer composites them (render/layers.h): every fragment of a
// pixel, shaded, sorted by depth, and composited nearest first over the background until one of
// alpha 1 hides the rest (a fragment of alpha 0 shows nothing). The colours are the result.
// Edge mask: a pixel is an edge if any holds: rule 3 or 4 above for any of its fragments; a
// neighbour has another number of fragments (the silhouette of some layer); or at some depth
// rank the neighbour's fragment is of a triangle not connected to this one's, or connected but
// whose depth jumps as in rule 2.
// With s.wireframe, the wireframe drawn filled (render/wireframe.h): of each triangle only the
// fragments within half a pixel of one of its edges, along the axis that edge crosses more
// steeply, computed in double from the screen derivatives of the corner barycentrics
// (perspective-correct, as the GPU interpolates them); a
// fragment within 1/128 pixel of that threshold makes its pixel an edge. The neighbour rules
// compare all the triangles' fragments, kept or not: the lines themselves are not edges.
OracleImage renderOracleComposited(const State& s, const Mesh& mesh, const OracleOptions& options = {});

// The lit colour of one surface point, in eye space (exposed for unit tests); clamped to [0,1].
// pos: eye-space position; n: eye-space unit normal. Ignores afficheNormales.
glm::dvec4 oracleLight(const State& s, const glm::dvec3& pos, const glm::dvec3& n);

// The spot factor for the cosine of the angle between the spot axis and the direction from
// the light to the point (1 for a point light, spotCutoff >= 180).
double oracleSpotFactor(const State& s, double cosGamma);

}  // namespace tp3
