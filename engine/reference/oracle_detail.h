// Internals of the oracle shared by its .cpp files: lighting frame, clipping, rasterization.
#pragma once
#include <array>
#include <cstdint>
#include <vector>
#include <glm/glm.hpp>
#include "io/image.h"
#include "scene/state.h"

namespace tp3::oracle_detail {

// ---- lighting ----

// The light expressed in eye space once per frame.
struct LightFrame {
    glm::dvec3 position;
    glm::dvec3 spotDirection;  // unit
};
LightFrame lightFrame(const State& s, const glm::dmat4& view);
// oracleLight with a precomputed frame.
glm::dvec4 lightPoint(const State& s, const LightFrame& frame, const glm::dvec3& pos,
                      const glm::dvec3& n);

// Bilinear sample of mip 0 with REPEAT wrapping, Vulkan's texel-centre convention
// (row 0 of the image is v = 0).
glm::dvec4 sampleBilinear(const ImageRGBA8& image, const glm::dvec2& uv);
// Vulkan's LINEAR / LINEAR / MIPMAP_LINEAR sampling at level of detail lambda (log2 of the
// texel footprint): bilinear on level 0 when magnifying, else a blend of the two levels.
glm::dvec4 sampleTrilinear(const std::vector<ImageRGBA8>& mips, const glm::dvec2& uv, double lambda);
// The fragment shader's texturing step: the lit colour modulated by the texel, with the
// black-texel mode.
glm::dvec4 applyTexture(const State& s, const glm::dvec4& lit, const glm::dvec4& texel);

// ---- clipping ----

// A vertex as the rasterizer sees it: clip position plus the varyings, all linear in clip space.
struct ClipVertex {
    glm::dvec4 clip;
    glm::dvec3 eyePosition;
    glm::dvec3 eyeNormal;  // interpolated vertex normal (not renormalised)
    glm::dvec4 color;      // Gouraud: the clamped per-vertex colour
    glm::dvec4 backColor;  // Gouraud with LightModel.twoSide: the colour lit with -N
    glm::dvec2 texCoord;
    glm::dvec3 corner{0.0};  // the filled wireframe's barycentric of the mesh triangle's corner
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t);
// Sutherland-Hodgman against 0 <= z <= w (Vulkan depth clipping) and a wide x/y guard band
// (which changes nothing inside the image but keeps window coordinates small).
std::vector<ClipVertex> clipPolygon(std::vector<ClipVertex> polygon);

// ---- rasterization ----

constexpr int kSubpixelBits = 8;  // GPUs (lavapipe included) snap vertices to 1/256 pixel
constexpr double kGuardBand = 16.0;

constexpr int64_t kOne = int64_t(1) << kSubpixelBits;  // one pixel in fixed point

// One edge in fixed point, oriented so that the inside is E >= 0.
struct FixedEdge {
    int64_t dx = 0, dy = 0, x0 = 0, y0 = 0;
    int64_t bias = 0;     // 0 on top/left edges (a sample on them is covered), -1 otherwise
    double length = 0.0;  // in fixed units

    FixedEdge() = default;
    FixedEdge(int64_t ax, int64_t ay, int64_t bx, int64_t by);
    int64_t at(int64_t sx, int64_t sy) const { return dx * (sy - y0) - dy * (sx - x0); }
    // The distance from a sample to the edge line, in pixels, given the edge's value there.
    double distance(int64_t value) const;
};

// One triangle after clipping, ready to rasterize.
struct RasterTriangle {
    std::array<ClipVertex, 3> v;
    std::array<glm::dvec3, 3> window;  // x, y in pixels (y down, row 0 at the top), depth
    int source = -1;                   // mesh triangle index
    bool front = true;                 // Vulkan's facing (gl_FrontFacing)

    // Coverage setup (prepare): snapped edges, edges[k] opposite vertex opposite[k].
    std::array<FixedEdge, 3> edges;
    std::array<int, 3> opposite{};
    double fixedArea = 0.0;         // 0: degenerate after snapping, draws nothing
    int x0 = 0, x1 = -1, y0 = 0, y1 = -1;  // pixel bounding box inside the image
};

// Snaps the window positions and sets up the edges and the bounding box.
void prepare(RasterTriangle& t, int width, int height);
// The triangle's three edge values at the centre of pixel (px, py); true if it covers it.
bool covers(const RasterTriangle& t, int px, int py, std::array<int64_t, 3>& e);
// Screen-space barycentrics at the centre of pixel (px, py) (unsnapped, as the GPU's
// interpolation setup uses the float positions; the snapped edges only decide coverage).
glm::dvec3 barycentrics(const RasterTriangle& t, int px, int py, const std::array<int64_t, 3>& e);
// Screen-space barycentrics of the (unsnapped) triangle at any window point, inside or not.
glm::dvec3 barycentricsAt(const RasterTriangle& t, const glm::dvec2& p);
// Distance in pixels from the centre of pixel (px, py) to the nearest edge of the triangle.
double edgeDistance(const RasterTriangle& t, const std::array<int64_t, 3>& e);

// Which mesh triangles are connected (share a vertex position): seams of duplicated vertices
// are welded, so a continuous surface is connected across them.
class Topology {
public:
    Topology(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices);
    bool connected(int triangleA, int triangleB) const;

private:
    std::vector<std::array<uint32_t, 3>> welded_;
};

// Per-pixel results of the visibility pass (small on purpose: page faults on fresh memory
// cost more than the rasterization itself; barycentrics are recomputed when shading).
struct RasterBuffers {
    int width = 0, height = 0;
    std::vector<int32_t> triangle;    // index into the RasterTriangle list, -1 if none
    std::vector<double> depth;        // cleared to 1
    std::vector<uint8_t> tie;         // a depth tie with an unconnected triangle
    std::vector<uint16_t> fragments;  // fragments generated before the depth test

    RasterBuffers(int w, int h);
};

// The window position of a clip-space vertex (negative-height viewport, depth range [0,1]).
glm::dvec3 toWindow(const glm::dvec4& clip, int width, int height);
// Screen-space depth slope |dz/dx| + |dz/dy| of a triangle, in depth units per pixel.
double depthSlope(const RasterTriangle& t);
// Visibility of one triangle: coverage (top-left rule), depth test LESS, edge diagnostics.
void rasterize(const std::vector<RasterTriangle>& triangles, int index, const Topology& topology,
               RasterBuffers& buffers);

}  // namespace tp3::oracle_detail
