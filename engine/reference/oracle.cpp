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
        const std::array<ClipVertex, 3> corners = {vertices[mesh.indices[i]],
                                                   vertices[mesh.indices[i + 1]],
                                                   vertices[mesh.indices[i + 2]]};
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
glm::dvec4 sampleTexture(const RasterTriangle& t, const std::vector<ImageRGBA8>& mips, int px, int py) {
    const glm::dvec2 c(px + 0.5, py + 0.5);
    const glm::dvec2 size(mips[0].width, mips[0].height);
    const glm::dvec2 dx = (texCoordAt(t, c + glm::dvec2(0.5, 0)) - texCoordAt(t, c - glm::dvec2(0.5, 0))) * size;
    const glm::dvec2 dy = (texCoordAt(t, c + glm::dvec2(0, 0.5)) - texCoordAt(t, c - glm::dvec2(0, 0.5))) * size;
    const double rho = std::max(glm::length(dx), glm::length(dy));
    const double lambda = rho > 0.0 ? std::log2(rho) : -1.0;
    return sampleTrilinear(mips, texCoordAt(t, c), lambda);
}

// The fragment stage for one pixel of triangle t with screen barycentrics lambda.
Surface shadeFragment(const State& s, const DoubleFrame& f, const Assembly& a,
                      const RasterTriangle& t, const glm::dvec3& lambda,
                      const std::vector<ImageRGBA8>* texture, int px, int py) {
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
        out.color = applyTexture(s, out.color, sampleTexture(t, *texture, px, py));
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

}  // namespace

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
