// The oracle's frame: vertex stage, primitive assembly and clipping, visibility, then shading
// of the front-most surface of each pixel (deferred, so each pixel is lit once) and the
// edge mask the image comparisons skip.
#include "reference/oracle.h"
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include "reference/oracle_detail.h"

namespace tp3 {
namespace {

using namespace oracle_detail;

// The frame's matrices in double; the float ones are what the GPU receives, so start there.
struct DoubleFrame {
    glm::dmat4 modelView;
    glm::dmat4 projection;
    glm::dmat3 normal;  // inverse-transpose of the upper 3x3 of view * model
    LightFrame light;
};

DoubleFrame makeFrame(const State& s) {
    const FrameMatrices f = computeMatrices(s);
    DoubleFrame d;
    d.modelView = glm::dmat4(f.view) * glm::dmat4(f.model);
    d.projection = glm::dmat4(f.projection);
    d.normal = glm::inverse(glm::transpose(glm::dmat3(d.modelView)));
    d.light = lightFrame(s, glm::dmat4(f.view));
    return d;
}

glm::dvec4 normalColor(const glm::dvec3& n) { return glm::dvec4(0.5 + 0.5 * n, 1.0); }

// What a pixel or a vertex shows for a point and the normal the model chose.
glm::dvec4 shadePoint(const State& s, const DoubleFrame& f, const glm::dvec3& p,
                      const glm::dvec3& n) {
    return s.varsUnif.afficheNormales ? normalColor(n) : lightPoint(s, f.light, p, n);
}

// normalize() that survives a zero vector (an interpolated normal can vanish).
glm::dvec3 safeNormalize(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double len = glm::length(v);
    return len > 1e-300 ? v / len : fallback;
}

// The vertex stage: eye-space position and normal, clip position, Gouraud colour.
std::vector<ClipVertex> transformVertices(const State& s, const DoubleFrame& f, const Mesh& mesh) {
    std::vector<ClipVertex> out(mesh.vertices.size());
    const glm::dvec2 slide(textureOffset(s));
    const bool gouraud = s.varsUnif.typeIllumination == Gouraud;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        ClipVertex& c = out[i];
        c.eyePosition = glm::dvec3(f.modelView * glm::dvec4(glm::dvec3(v.position), 1.0));
        c.eyeNormal = safeNormalize(f.normal * glm::dvec3(v.normal), glm::dvec3(0, 0, 1));
        c.clip = f.projection * glm::dvec4(c.eyePosition, 1.0);
        c.texCoord = glm::dvec2(v.texCoord) + slide;
        // The vertex shader's colour is clamped before the GPU interpolates it; two-sided, it
        // also lights the back side (the normal reversed) for the back faces.
        c.color = gouraud ? glm::clamp(shadePoint(s, f, c.eyePosition, c.eyeNormal), 0.0, 1.0)
                          : glm::dvec4(0.0);
        c.backColor = gouraud && s.LightModel.twoSide
                          ? glm::clamp(shadePoint(s, f, c.eyePosition, -c.eyeNormal), 0.0, 1.0)
                          : glm::dvec4(0.0);
    }
    return out;
}

// Lambert's normal (the geometry shader's): the eye-space cross product of two edges in index
// order, so it follows the winding. Zero where the triangle is degenerate.
glm::dvec3 faceNormal(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
    const glm::dvec3 e1 = b.eyePosition - a.eyePosition, e2 = c.eyePosition - a.eyePosition;
    const glm::dvec3 n = glm::cross(e1, e2);
    const double len = glm::length(n);
    return len > 1e-12 * glm::length(e1) * glm::length(e2) ? n / len : glm::dvec3(0.0);
}

struct Assembly {
    std::vector<RasterTriangle> triangles;
    std::vector<glm::dvec3> faceNormals;  // per mesh triangle
};

// Clips one mesh triangle and appends its fan of window-space triangles.
// Vulkan's facing: the signed area in framebuffer coordinates (y down), positive when the
// triangle turns counter-clockwise on screen, which with our negative-height viewport is the
// mesh's counter-clockwise front.
bool frontFacing(const RasterTriangle& t) {
    double a = 0;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec3& p = t.window[i];
        const glm::dvec3& q = t.window[(i + 1) % 3];
        a -= p.x * q.y - q.x * p.y;
    }
    return a > 0;
}

bool culled(const RasterTriangle& t, OracleCull cull) {
    if (cull == OracleCull::None) return false;
    return cull == OracleCull::Back ? !t.front : t.front;
}

void assembleTriangle(const std::array<ClipVertex, 3>& corners, int source, int width, int height,
                      OracleCull cull, std::vector<RasterTriangle>& out) {
    const std::vector<ClipVertex> polygon =
        clipPolygon(std::vector<ClipVertex>(corners.begin(), corners.end()));
    for (size_t i = 1; i + 1 < polygon.size(); ++i) {
        RasterTriangle t;
        t.v = {polygon[0], polygon[i], polygon[i + 1]};
        t.source = source;
        bool valid = true;
        for (int k = 0; k < 3; ++k) {
            valid = valid && t.v[k].clip.w > 0.0;
            t.window[k] = toWindow(t.v[k].clip, width, height);
        }
        if (!valid) continue;
        t.front = frontFacing(t);
        if (culled(t, cull)) continue;
        prepare(t, width, height);
        out.push_back(t);
    }
}

Assembly assemble(const State& s, const std::vector<ClipVertex>& vertices, const Mesh& mesh,
                  OracleCull cull) {
    Assembly a;
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        std::array<ClipVertex, 3> corners = {vertices[mesh.indices[i]], vertices[mesh.indices[i + 1]],
                                             vertices[mesh.indices[i + 2]]};
        for (int k = 0; k < 3; ++k) corners[k].corner[k] = 1.0;
        a.faceNormals.push_back(faceNormal(corners[0], corners[1], corners[2]));
        assembleTriangle(corners, int(i / 3), s.width, s.height, cull, a.triangles);
    }
    return a;
}

struct Surface {
    glm::dvec3 position, normal;
    glm::dvec4 color;
};

// Perspective-correct texture coordinates of triangle t at a window point.
glm::dvec2 texCoordAt(const RasterTriangle& t, const glm::dvec2& p) {
    const glm::dvec3 lambda = barycentricsAt(t, p);
    glm::dvec3 w(lambda[0] / t.v[0].clip.w, lambda[1] / t.v[1].clip.w, lambda[2] / t.v[2].clip.w);
    w /= w[0] + w[1] + w[2];
    return w[0] * t.v[0].texCoord + w[1] * t.v[1].texCoord + w[2] * t.v[2].texCoord;
}

// The texel at the centre of pixel (px, py), with the level of detail from the derivatives of
// the coordinates over one pixel (central differences of the triangle's own interpolation).
// A sampler's deviation from exact sampling (positions in texels of level 0, LOD in levels).
struct SamplerShift {
    glm::dvec2 texels{0.0};
    double lod = 0.0;
    // The scale factor from the largest component of the derivatives rather than their length,
    // as the specification allows and llvmpipe does (up to half a level of detail less).
    bool componentRho = false;
    // The filtered texel rounded to the format's precision (llvmpipe filters 8-bit texels in
    // 8-bit arithmetic): up to this much off, every channel alike.
    double texelOffset = 0.0;
};

glm::dvec4 sampleTexture(const RasterTriangle& t, const std::vector<ImageRGBA8>& mips, int px, int py,
                         const SamplerShift& shift) {
    const glm::dvec2 c(px + 0.5, py + 0.5);
    const glm::dvec2 size(mips[0].width, mips[0].height);
    const glm::dvec2 dx = (texCoordAt(t, c + glm::dvec2(0.5, 0)) - texCoordAt(t, c - glm::dvec2(0.5, 0))) * size;
    const glm::dvec2 dy = (texCoordAt(t, c + glm::dvec2(0, 0.5)) - texCoordAt(t, c - glm::dvec2(0, 0.5))) * size;
    const double rho = shift.componentRho ? std::max({std::abs(dx.x), std::abs(dx.y), std::abs(dy.x), std::abs(dy.y)})
                                          : std::max(glm::length(dx), glm::length(dy));
    const double lambda = (rho > 0.0 ? std::log2(rho) : -1.0) + shift.lod;
    return sampleTrilinear(mips, texCoordAt(t, c) + shift.texels / size, lambda);
}

// The fragment stage for one pixel of triangle t with screen barycentrics lambda.
Surface shadeFragment(const State& s, const DoubleFrame& f, const Assembly& a,
                      const RasterTriangle& t, const glm::dvec3& lambda,
                      const std::vector<ImageRGBA8>* texture, int px, int py, const SamplerShift& shift = {}) {
    // Perspective-correct weights: screen barycentrics divided by clip w, renormalised.
    glm::dvec3 w(lambda[0] / t.v[0].clip.w, lambda[1] / t.v[1].clip.w, lambda[2] / t.v[2].clip.w);
    w /= w[0] + w[1] + w[2];
    Surface out;
    out.position = w[0] * t.v[0].eyePosition + w[1] * t.v[1].eyePosition + w[2] * t.v[2].eyePosition;
    const glm::dvec3 interpolated =
        w[0] * t.v[0].eyeNormal + w[1] * t.v[1].eyeNormal + w[2] * t.v[2].eyeNormal;
    const glm::dvec3 face = a.faceNormals[size_t(t.source)];
    out.normal = safeNormalize(interpolated, face);
    // Two-sided lighting (OpenGL's GL_LIGHT_MODEL_TWO_SIDE): a back face is lit as the other
    // side of the surface, its normal reversed; one-sided, it is lit like the front.
    const bool back = s.LightModel.twoSide && !t.front;

    switch (s.varsUnif.typeIllumination) {
        case Gouraud:
            out.color = back ? w[0] * t.v[0].backColor + w[1] * t.v[1].backColor + w[2] * t.v[2].backColor
                             : w[0] * t.v[0].color + w[1] * t.v[1].color + w[2] * t.v[2].color;
            if (back) out.normal = -out.normal;
            break;
        case Lambert:
            if (face != glm::dvec3(0.0)) out.normal = face;
            if (back) out.normal = -out.normal;
            out.color = shadePoint(s, f, out.position, out.normal);
            break;
        default:  // Phong, and any unknown value
            if (back) out.normal = -out.normal;
            out.color = shadePoint(s, f, out.position, out.normal);
            break;
    }
    out.color = glm::clamp(out.color, 0.0, 1.0);
    if (s.varsUnif.texnumero != TextureNone && !s.varsUnif.afficheNormales) {
        if (!texture) throw std::invalid_argument("renderOracle: the state is textured but no texture was given");
        const glm::dvec4 texel = sampleTexture(t, *texture, px, py, shift) + glm::dvec4(glm::dvec3(shift.texelOffset), 0.0);
        out.color = applyTexture(s, out.color, glm::clamp(texel, 0.0, 1.0));
    }
    return out;
}

OracleImage emptyImage(const State& s) {
    OracleImage img;
    img.width = s.width;
    img.height = s.height;
    const size_t n = s.width > 0 && s.height > 0 ? size_t(s.width) * size_t(s.height) : 0;
    img.color.assign(n, glm::clamp(glm::dvec4(s.background), 0.0, 1.0));
    img.covered.assign(n, 0);
    img.edge.assign(n, 0);
    img.triangle.assign(n, -1);
    img.position.assign(n, glm::dvec3(0.0));
    img.normal.assign(n, glm::dvec3(0.0));
    // depth and fragments come from the visibility pass
    return img;
}

void shadePixel(const State& s, const DoubleFrame& f, const Assembly& a, const RasterBuffers& b,
                int x, int y, const std::vector<ImageRGBA8>* texture, OracleImage& img) {
    const size_t p = size_t(y) * b.width + x;
    const RasterTriangle& t = a.triangles[size_t(b.triangle[p])];
    std::array<int64_t, 3> e{};
    covers(t, x, y, e);  // true: this triangle won the pixel
    const Surface surface = shadeFragment(s, f, a, t, barycentrics(t, x, y, e), texture, x, y);
    img.color[p] = surface.color;
    img.position[p] = surface.position;
    img.normal[p] = surface.normal;
    img.covered[p] = 1;
    img.triangle[p] = t.source;
}

void shadeImage(const State& s, const DoubleFrame& f, const Assembly& a, const RasterBuffers& b,
                const std::vector<ImageRGBA8>* texture, OracleImage& img) {
    for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x)
            if (b.triangle[size_t(y) * b.width + x] >= 0) shadePixel(s, f, a, b, x, y, texture, img);
}

// Rule 2 of the edge mask for a pair of covered neighbours.
bool surfaceBreak(const Assembly& a, const Topology& topology, const std::vector<double>& slopes,
                  const RasterBuffers& b, size_t p, size_t q) {
    const int tp = b.triangle[p], tq = b.triangle[q];
    const int sp = a.triangles[size_t(tp)].source, sq = a.triangles[size_t(tq)].source;
    if (sp == sq) return false;
    if (!topology.connected(sp, sq)) return true;
    // Connected triangles can still fold over each other: a jump no slope explains.
    const double bound = 4.0 * (slopes[size_t(tp)] + slopes[size_t(tq)]) + 1e-9;
    return std::abs(b.depth[p] - b.depth[q]) > bound;
}

// Rule 3: the GPU's float positions may snap 1/256 pixel away from the oracle's.
bool nearTriangleEdge(const Assembly& a, const RasterBuffers& b, int x, int y) {
    constexpr double kNearEdge = 1.0 / 128.0;  // pixels
    const RasterTriangle& t = a.triangles[size_t(b.triangle[size_t(y) * b.width + x])];
    std::array<int64_t, 3> e{};
    covers(t, x, y, e);
    return edgeDistance(t, e) < kNearEdge;
}

bool isEdgePixel(const Assembly& a, const Topology& topology, const std::vector<double>& slopes,
                 const RasterBuffers& b, int x, int y) {
    const size_t p = size_t(y) * b.width + x;
    const bool covered = b.triangle[p] >= 0;
    if (covered && (b.tie[p] || nearTriangleEdge(a, b, x, y))) return true;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= b.width || ny >= b.height)
                continue;
            const size_t q = size_t(ny) * b.width + nx;
            if ((b.triangle[q] >= 0) != covered) return true;
            if (covered && surfaceBreak(a, topology, slopes, b, p, q)) return true;
        }
    }
    return false;
}

void markEdges(const Assembly& a, const Topology& topology, const RasterBuffers& b,
               OracleImage& img) {
    std::vector<double> slopes(a.triangles.size());
    for (size_t i = 0; i < a.triangles.size(); ++i) slopes[i] = depthSlope(a.triangles[i]);
    for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x)
            img.edge[size_t(y) * b.width + x] = isEdgePixel(a, topology, slopes, b, x, y) ? 1 : 0;
}

std::vector<glm::vec3> positionsOf(const Mesh& mesh) {
    std::vector<glm::vec3> p;
    p.reserve(mesh.vertices.size());
    for (const Vertex& v : mesh.vertices) p.push_back(v.position);
    return p;
}

// ---- the composited oracle (transparent texels in depth order) ----

struct LayerFragment {
    double z = 1.0;
    // Linear in the distance, as the renderer's key (shaders/layers.glsl): the clip w in
    // perspective, the window depth in orthographic projection.
    double key = 1.0;
    int triangle = -1;  // into Assembly::triangles
    bool nearEdge = false;
    bool kept = true;  // the wireframe: within half a pixel of an edge (wireframeTest)
};

// The filled wireframe's corner barycentrics of t at a window point, perspective-correct as
// the GPU interpolates them (shaders/model.vert says why not noperspective).
glm::dvec3 cornerAt(const RasterTriangle& t, const glm::dvec2& p) {
    const glm::dvec3 lambda = barycentricsAt(t, p);
    glm::dvec3 w(lambda[0] / t.v[0].clip.w, lambda[1] / t.v[1].clip.w, lambda[2] / t.v[2].clip.w);
    w /= w[0] + w[1] + w[2];
    return w[0] * t.v[0].corner + w[1] * t.v[1].corner + w[2] * t.v[2].corner;
}

// The filled wireframe's test (shaders/surface.glsl offTheEdges) at the centre of pixel
// (px, py) of t: kept where the sample lies at most half a pixel from an edge of the mesh
// triangle along the axis that edge crosses more steeply: corner[k] over its change per pixel
// along that axis. The GPU takes that change across its 2x2 quad, from either of the quad's
// rows (columns): under perspective the change varies over the quad, so the test is made with
// each, and a pixel where they decide apart is uncertain.
struct WireframeTest {
    bool kept = false;
    bool uncertain = false;  // within kNearThreshold of deciding otherwise, or decided apart
};

WireframeTest wireframeTest(const RasterTriangle& t, int px, int py) {
    // The GPU's window positions are the oracle's to about 1e-4 pixel; its interpolation of
    // the corner and its differences add as little. 1/128 pixel, as rule 3 of the edge mask,
    // is far beyond both.
    constexpr double kNearThreshold = 1.0 / 128.0;
    auto at = [&t](int x, int y) { return cornerAt(t, glm::dvec2(x + 0.5, y + 0.5)); };
    const glm::dvec3 value = at(px, py);
    const int qx = px & ~1, qy = py & ~1;
    bool kept[4]{}, undecided = false;
    for (int row = 0; row < 2; ++row)
        for (int column = 0; column < 2; ++column) {
            const glm::dvec3 dx = at(qx + 1, qy + row) - at(qx, qy + row);
            const glm::dvec3 dy = at(qx + column, qy + 1) - at(qx + column, qy);
            bool& k = kept[row * 2 + column];
            for (int c = 0; c < 3; ++c) {
                const double perPixel = std::max(std::abs(dx[c]), std::abs(dy[c]));
                if (!(perPixel > 0.0)) {  // no gradient (a sliver): the GPU's decision is rounding's
                    undecided = true;
                    continue;
                }
                const double distance = value[c] / perPixel;  // pixels along that axis
                if (distance < 0.5 - kNearThreshold) k = true;
                else if (distance <= 0.5 + kNearThreshold) undecided = true;  // the GPU keeps 0.5 itself
            }
        }
    WireframeTest w;
    w.kept = kept[0] && kept[1] && kept[2] && kept[3];
    const bool any = kept[0] || kept[1] || kept[2] || kept[3];
    w.uncertain = (any && !w.kept) || (!w.kept && undecided);
    return w;
}

// Every fragment of every triangle, per pixel, nearest first; in the filled wireframe, those
// off the edges too, marked not kept.
std::vector<std::vector<LayerFragment>> allFragments(const Assembly& a, int width, int height, bool perspective,
                                                     bool wireframe) {
    constexpr double kNearEdge = 1.0 / 128.0;
    std::vector<std::vector<LayerFragment>> out(size_t(width) * height);
    for (size_t i = 0; i < a.triangles.size(); ++i) {
        const RasterTriangle& t = a.triangles[i];
        if (t.fixedArea == 0.0) continue;
        std::array<int64_t, 3> e{};
        for (int py = t.y0; py <= t.y1; ++py)
            for (int px = t.x0; px <= t.x1; ++px) {
                if (!covers(t, px, py, e)) continue;
                const glm::dvec3 l = barycentrics(t, px, py, e);
                const double z = std::clamp(l[0] * t.window[0].z + l[1] * t.window[1].z + l[2] * t.window[2].z, 0.0, 1.0);
                double key = z;
                if (perspective) {  // 1/w is affine in screen space
                    const double invW = l[0] / t.v[0].clip.w + l[1] / t.v[1].clip.w + l[2] / t.v[2].clip.w;
                    key = 1.0 / invW;
                }
                LayerFragment f{z, key, int(i), edgeDistance(t, e) < kNearEdge};
                if (wireframe) {
                    const WireframeTest w = wireframeTest(t, px, py);
                    f.kept = w.kept;
                    f.nearEdge = f.nearEdge || w.uncertain;
                }
                out[size_t(py) * width + px].push_back(f);
            }
    }
    for (auto& list : out)
        std::sort(list.begin(), list.end(), [](const LayerFragment& x, const LayerFragment& y) { return x.key < y.key; });
    return out;
}

// Whether the surfaces differ between neighbours p and q within the first `shown` depth ranks
// (those in front of, and including, the first opaque fragment of either).
bool layersBreak(const Assembly& a, const Topology& topology, const std::vector<double>& slopes,
                 const std::vector<LayerFragment>& p, const std::vector<LayerFragment>& q, size_t shown) {
    for (size_t k = 0; k < shown; ++k) {
        if (k >= p.size() || k >= q.size()) return k < p.size() || k < q.size();
        const int sp = a.triangles[size_t(p[k].triangle)].source, sq = a.triangles[size_t(q[k].triangle)].source;
        if (sp == sq) continue;
        if (!topology.connected(sp, sq)) return true;
        const double bound = 4.0 * (slopes[size_t(p[k].triangle)] + slopes[size_t(q[k].triangle)]) + 1e-9;
        if (std::abs(p[k].z - q[k].z) > bound) return true;
    }
    return false;
}

// Two fragments of unconnected surfaces whose keys the GPU's float key may not order as the
// exact ones are: within 1e-6 in orthographic depth, or within 1e-5 of the distance in
// perspective (the window depth's 1e-6 closed in with the near plane: at near 1e-4, 35 units
// away, it spanned 1.2 units).
bool layerTie(const Topology& topology, const Assembly& a, const std::vector<LayerFragment>& list, bool perspective) {
    for (size_t k = 0; k + 1 < list.size(); ++k)
        if (list[k + 1].key - list[k].key <= (perspective ? 1e-5 * list[k + 1].key : 1e-6) &&
            !topology.connected(a.triangles[size_t(list[k].triangle)].source, a.triangles[size_t(list[k + 1].triangle)].source))
            return true;
    return false;
}

}  // namespace

OracleImage renderOracleComposited(const State& s, const Mesh& mesh, const OracleOptions& options) {
    OracleImage img = emptyImage(s);
    if (s.width <= 0 || s.height <= 0) return img;
    const DoubleFrame f = makeFrame(s);
    const Assembly a = assemble(s, transformVertices(s, f, mesh), mesh, options.cull);
    const Topology topology(positionsOf(mesh), mesh.indices);
    const std::vector<std::vector<LayerFragment>> fragments =
        allFragments(a, s.width, s.height, s.perspective, s.wireframe);
    std::vector<double> slopes(a.triangles.size());
    for (size_t i = 0; i < a.triangles.size(); ++i) slopes[i] = depthSlope(a.triangles[i]);
    img.depth.assign(fragments.size(), 1.0);
    img.fragments.assign(fragments.size(), 0);
    std::vector<size_t> shown(fragments.size(), 0);  // ranks up to the first opaque fragment
    // The exact sampler first, then the ones the device's precision allows.
    std::vector<SamplerShift> shifts{{}};
    if (options.subTexelBits > 0 && options.mipmapBits > 0) {
        const double d = std::ldexp(1.0, -options.subTexelBits), l = std::ldexp(1.0, -options.mipmapBits);
        // The corners of the box of deviations: positions, and the level of detail from the
        // exact scale factor up or the component one down.
        for (double du : {-d, d})
            for (double dv : {-d, d})
                for (bool component : {false, true})
                    for (double texel : {-1.0 / 255, 1.0 / 255})
                        shifts.push_back({{du, dv}, component ? -l : l, component, texel});
        img.low.assign(fragments.size(), glm::dvec4(1.0));
        img.high.assign(fragments.size(), glm::dvec4(0.0));
    }
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const size_t p = size_t(y) * s.width + x;
            const std::vector<LayerFragment>& list = fragments[p];
            const size_t kept = size_t(std::count_if(list.begin(), list.end(), [](const LayerFragment& f) { return f.kept; }));
            img.fragments[p] = uint16_t(std::min<size_t>(kept, UINT16_MAX));
            const glm::dvec4 bg = img.color[p];
            bool edge = layerTie(topology, a, list, s.perspective);
            for (size_t j = 0; j < shifts.size(); ++j) {
                glm::dvec3 colour(0.0);
                double alpha = 0.0;
                size_t ranks = 0;
                for (const LayerFragment& frag : list) {
                    if (alpha >= 1.0) break;  // hidden
                    ++ranks;
                    edge = edge || frag.nearEdge;
                    if (!frag.kept) continue;  // the wireframe's: discarded, nothing at all
                    const RasterTriangle& t = a.triangles[size_t(frag.triangle)];
                    std::array<int64_t, 3> e{};
                    covers(t, x, y, e);
                    const Surface surface =
                        shadeFragment(s, f, a, t, barycentrics(t, x, y, e), options.texture, x, y, shifts[j]);
                    const double fa = std::clamp(surface.color.a, 0.0, 1.0);
                    if (!(fa > 0.0)) continue;  // fully transparent: nothing at all
                    if (j == 0 && img.triangle[p] < 0) {  // the nearest fragment that shows
                        img.triangle[p] = t.source;
                        img.position[p] = surface.position;
                        img.normal[p] = surface.normal;
                        img.depth[p] = frag.z;
                    }
                    colour += (1.0 - alpha) * fa * glm::dvec3(surface.color);
                    alpha += (1.0 - alpha) * fa;
                }
                const glm::dvec4 c(colour + (1.0 - alpha) * glm::dvec3(bg), alpha + (1.0 - alpha) * bg.a);
                shown[p] = std::max(shown[p], ranks);
                if (j == 0) img.color[p] = c;
                if (!img.low.empty()) {
                    img.low[p] = glm::min(img.low[p], c);
                    img.high[p] = glm::max(img.high[p], c);
                }
            }
            img.covered[p] = kept > 0;
            img.edge[p] = edge;
        }
    // Silhouettes and occlusion boundaries of the layers that show, once every pixel's are known.
    std::vector<uint8_t> edges = img.edge;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const size_t p = size_t(y) * s.width + x;
            for (int dy = -1; dy <= 1 && !edges[p]; ++dy)
                for (int dx = -1; dx <= 1 && !edges[p]; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= s.width || ny >= s.height) continue;
                    const size_t q = size_t(ny) * s.width + nx;
                    edges[p] = layersBreak(a, topology, slopes, fragments[p], fragments[q], std::max(shown[p], shown[q]));
                }
        }
    img.edge = std::move(edges);
    return img;
}

OracleImage renderOracle(const State& s, const Mesh& mesh, const OracleOptions& options) {
    OracleImage img = emptyImage(s);
    if (s.width <= 0 || s.height <= 0) return img;
    const DoubleFrame f = makeFrame(s);
    const Assembly a = assemble(s, transformVertices(s, f, mesh), mesh, options.cull);
    const Topology topology(positionsOf(mesh), mesh.indices);

    RasterBuffers buffers(s.width, s.height);
    for (size_t i = 0; i < a.triangles.size(); ++i) rasterize(a.triangles, int(i), topology, buffers);
    shadeImage(s, f, a, buffers, options.texture, img);
    markEdges(a, topology, buffers, img);
    img.depth = std::move(buffers.depth);
    img.fragments = std::move(buffers.fragments);
    return img;
}

}  // namespace tp3
