#include "scene/shapes.h"
#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include "scene/teapot_data.h"

namespace tp3 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Everything is computed in double and stored in float, so that seams and poles land on the
// same float values however they are reached.
Vertex makeVertex(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec2& t) {
    return {glm::vec3(p), glm::vec3(glm::normalize(n)), glm::vec2(t)};
}

void addTriangle(Mesh& mesh, uint32_t a, uint32_t b, uint32_t c) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

uint32_t nextIndex(const Mesh& mesh) { return uint32_t(mesh.vertices.size()); }

// (cos, sin) of a fraction of a full turn; f = 1 gives exactly the values of f = 0, so the
// duplicated seam vertices coincide with the first ones.
glm::dvec2 turn(double f) {
    const double a = 2.0 * kPi * (f >= 1.0 ? 0.0 : f);
    return {std::cos(a), std::sin(a)};
}

// ---------------------------------------------------------------- parametric grids

using Surface = std::function<Vertex(double u, double v)>;

// cols x rows quads over (u, v) in [0,1]^2, counter-clockwise seen from the side that
// cross(dP/du, dP/dv) points to. The column u = 1 duplicates u = 0 (texture seam).
// A row flagged as a point (a pole, an apex) gets one vertex per column, taken at the
// column's middle so each triangle there has its own normal and texture coordinate, and one
// triangle per column instead of two, so no triangle has zero area.
void appendGrid(Mesh& mesh, int cols, int rows, bool firstRowIsPoint, bool lastRowIsPoint,
                const Surface& at) {
    auto isPoint = [&](int r) { return (r == 0 && firstRowIsPoint) || (r == rows && lastRowIsPoint); };
    std::vector<uint32_t> rowStart(rows + 1);
    for (int r = 0; r <= rows; ++r) {
        rowStart[r] = nextIndex(mesh);
        const double v = double(r) / rows;
        if (isPoint(r)) {
            for (int c = 0; c < cols; ++c) mesh.vertices.push_back(at((c + 0.5) / cols, v));
        } else {
            for (int c = 0; c <= cols; ++c) mesh.vertices.push_back(at(double(c) / cols, v));
        }
    }
    // Corner c of row r, for the quad of column `column`: a point row has one vertex per column.
    auto corner = [&](int r, int c, int column) { return rowStart[r] + uint32_t(isPoint(r) ? column : c); };
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
            const uint32_t p00 = corner(r, c, c), p10 = corner(r, c + 1, c);
            const uint32_t p01 = corner(r + 1, c, c), p11 = corner(r + 1, c + 1, c);
            if (!isPoint(r)) addTriangle(mesh, p00, p10, p11);
            if (!isPoint(r + 1)) addTriangle(mesh, p00, p11, p01);
        }
    }
}

// A flat disk of `slices` sectors at height z, facing +z (facingUp) or -z, with planar texture
// coordinates; its own vertices so its normals stay axial.
void appendDisk(Mesh& mesh, double radius, double z, bool facingUp, int slices) {
    const glm::dvec3 normal(0, 0, facingUp ? 1 : -1);
    const uint32_t centre = nextIndex(mesh);
    mesh.vertices.push_back(makeVertex({0, 0, z}, normal, {0.5, 0.5}));
    for (int i = 0; i < slices; ++i) {
        const glm::dvec2 cs = turn(double(i) / slices);
        mesh.vertices.push_back(makeVertex({radius * cs.x, radius * cs.y, z}, normal, 0.5 + 0.5 * cs));
    }
    for (int i = 0; i < slices; ++i) {
        const uint32_t a = centre + 1 + uint32_t(i), b = centre + 1 + uint32_t((i + 1) % slices);
        // The angle grows counter-clockwise seen from +z: reverse it for the disk facing -z.
        if (facingUp) addTriangle(mesh, centre, a, b);
        else addTriangle(mesh, centre, b, a);
    }
}

// ---------------------------------------------------------------- cube

struct CubeFace {
    glm::vec3 normal;
    glm::vec3 right;  // direction of increasing s, seen from outside
    glm::vec3 up;     // direction of increasing t; right x up = normal, so corners go CCW
    int dieNumber;
};

const CubeFace kCubeFaces[6] = {
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 1},    // front
    {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}, 6},  // back
    {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, 2},   // left
    {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}, 5},   // right
    {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}, 4},   // top: the cell's up is toward -z
    {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}, 3},   // bottom: the cell's up is toward +z
};

// Lower-left corner of a number's cell in the die atlas (t = 0 at the bottom of the image):
// rows from the top [ ][4][ ], [2][1][5], [ ][3][6].
glm::vec2 dieCell(int number) {
    const float third = 1.0f / 3.0f;
    switch (number) {
        case 1: return {third, third};
        case 2: return {0, third};
        case 3: return {third, 0};
        case 4: return {third, 2 * third};
        case 5: return {2 * third, third};
        default: return {2 * third, 0};  // 6
    }
}

// ---------------------------------------------------------------- teapot

struct PatchSample {
    glm::dvec3 p, du, dv, duv;  // position and partial derivatives
};

// Cubic Bernstein weights and their derivatives at t.
void bernstein(double t, double b[4], double d[4]) {
    const double s = 1.0 - t;
    b[0] = s * s * s;
    b[1] = 3 * t * s * s;
    b[2] = 3 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3 * s * s;
    d[1] = 3 * s * s - 6 * t * s;
    d[2] = 6 * t * s - 3 * t * t;
    d[3] = 3 * t * t;
}

glm::dvec3 controlPoint(int patch, int row, int col) {
    const float* c = teapot::kPoints[teapot::kPatches[patch][4 * row + col] - 1];
    return {c[0], c[1], c[2]};
}

// u runs along a row of the control net, v across the rows.
PatchSample evalPatch(int patch, double u, double v) {
    double bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    PatchSample s{};
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            const glm::dvec3 c = controlPoint(patch, i, j);
            s.p += bv[i] * bu[j] * c;
            s.du += bv[i] * du[j] * c;
            s.dv += dv[i] * bu[j] * c;
            s.duv += dv[i] * du[j] * c;
        }
    }
    return s;
}

// cross(dP/du, dP/dv), unnormalised. Where a patch edge collapses to a point (the lid's top,
// the bottom's centre) the derivative along that edge vanishes; near the edge it is
// (distance to the edge) * d2P/dudv, so that mixed derivative, signed toward the patch's
// inside, gives the limit direction of the normal instead of a zero vector.
glm::dvec3 patchNormal(const PatchSample& s, double u, double v) {
    constexpr double kTiny = 1e-9;
    glm::dvec3 pu = s.du, pv = s.dv;
    if (glm::length(pu) < kTiny) pu = v < 0.5 ? s.duv : -s.duv;
    if (glm::length(pv) < kTiny) pv = u < 0.5 ? s.duv : -s.duv;
    return glm::cross(pu, pv);
}

// A direction every outward normal of the part roughly agrees with.
glm::dvec3 outwardHint(teapot::Part part, const glm::dvec3& p) {
    switch (part) {
        case teapot::Part::Rim: return {0, 0, 1};  // the lip's top
        case teapot::Part::Body:
        case teapot::Part::Lid: return {p.x, p.y, 0};  // away from the axis
        case teapot::Part::Handle:
        case teapot::Part::Spout: return {0, p.y, 0};  // each patch is one half (y<0 or y>0) of a tube
        case teapot::Part::Bottom: return {0, 0, -1};
    }
    return {0, 0, 1};
}

// Whether cross(dP/du, dP/dv) points inward, from samples inside the patch. With u along the
// rows of the classic table every one of its 32 patches comes out outward (the tests check
// it part by part), but copies of the table differ in how they list some patches (the
// bottom, added later, most of all), so the orientation is checked rather than assumed.
bool patchIsInsideOut(int patch) {
    const teapot::Part part = teapot::partOf(patch);
    double agreement = 0.0;
    for (int i = 1; i <= 5; ++i) {
        for (int j = 1; j <= 5; ++j) {
            const double u = i / 6.0, v = j / 6.0;
            const PatchSample s = evalPatch(patch, u, v);
            agreement += glm::dot(glm::normalize(patchNormal(s, u, v)), outwardHint(part, s.p));
        }
    }
    return agreement < 0.0;
}

double triangleArea(const Mesh& mesh, uint32_t a, uint32_t b, uint32_t c) {
    const glm::dvec3 pa(mesh.vertices[a].position), pb(mesh.vertices[b].position),
        pc(mesh.vertices[c].position);
    return 0.5 * glm::length(glm::cross(pb - pa, pc - pa));
}

// Triangles with (numerically) no area: the half of each quad that touches a collapsed edge.
void addTriangleIfNotFlat(Mesh& mesh, uint32_t a, uint32_t b, uint32_t c) {
    constexpr double kFlat = 1e-9;  // real triangles of a 100 x 100 patch are above 1e-5
    if (triangleArea(mesh, a, b, c) > kFlat) addTriangle(mesh, a, b, c);
}

void appendPatch(Mesh& mesh, int patch, int n) {
    const bool flip = patchIsInsideOut(patch);
    const uint32_t base = nextIndex(mesh);
    for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) {
            const double u = double(c) / (n - 1), v = double(r) / (n - 1);
            const PatchSample s = evalPatch(patch, u, v);
            const glm::dvec3 normal = patchNormal(s, u, v);
            mesh.vertices.push_back(makeVertex(s.p, flip ? -normal : normal, {u, v}));
        }
    }
    auto at = [&](int r, int c) { return base + uint32_t(r * n + c); };
    for (int r = 0; r + 1 < n; ++r) {
        for (int c = 0; c + 1 < n; ++c) {
            const uint32_t p00 = at(r, c), p10 = at(r, c + 1), p01 = at(r + 1, c), p11 = at(r + 1, c + 1);
            if (flip) {  // reversed winding, so it stays counter-clockwise seen from outside
                addTriangleIfNotFlat(mesh, p00, p11, p10);
                addTriangleIfNotFlat(mesh, p00, p01, p11);
            } else {
                addTriangleIfNotFlat(mesh, p00, p10, p11);
                addTriangleIfNotFlat(mesh, p00, p11, p01);
            }
        }
    }
}

int segmentsOr(int tessellation, int byDefault) { return tessellation > 0 ? tessellation : byDefault; }

// appendGrid's triangles: two a quad, one where a row is a point.
size_t gridTriangles(int cols, int rows, int pointRows) { return size_t(cols) * (2 * size_t(rows) - pointRows); }

// The patch edges whose four control points are one point (the lid's top, the bottom's
// centre): each quad along one has a flat half, which appendPatch leaves out.
int collapsedPatchEdges() {
    int edges = 0;
    for (int patch = 0; patch < teapot::kPatchCount; ++patch) {
        auto collapsed = [&](auto pointAt) {
            for (int k = 1; k < 4; ++k)
                if (pointAt(k) != pointAt(0)) return false;
            return true;
        };
        edges += collapsed([&](int k) { return controlPoint(patch, 0, k); }) +
                 collapsed([&](int k) { return controlPoint(patch, 3, k); }) +
                 collapsed([&](int k) { return controlPoint(patch, k, 0); }) +
                 collapsed([&](int k) { return controlPoint(patch, k, 3); });
    }
    return edges;
}

}  // namespace

// ---------------------------------------------------------------- public

Mesh makeCube(float half, int texnumero) {
    Mesh mesh;
    const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // CCW in (right, up)
    for (const CubeFace& face : kCubeFaces) {
        const uint32_t first = nextIndex(mesh);
        for (const glm::vec2& k : corners) {
            const glm::vec3 p = half * (face.normal + k.x * face.right + k.y * face.up);
            const glm::vec2 local = 0.5f * (k + 1.0f);  // [0,1] across the face
            const glm::vec2 st = texnumero == TextureDice ? dieCell(face.dieNumber) + local / 3.0f
                                                          : 3.0f * local;  // the board three times
            mesh.vertices.push_back({p, face.normal, st});
        }
        addTriangle(mesh, first, first + 1, first + 2);
        addTriangle(mesh, first, first + 2, first + 3);
    }
    return mesh;
}

Mesh makeTorus(float tubeRadius, float ringRadius, int sides, int rings) {
    const double r = tubeRadius, R = ringRadius;
    Mesh mesh;
    // u around the ring (about z), v around the tube: cross(dP/du, dP/dv) is outward.
    appendGrid(mesh, std::max(rings, 3), std::max(sides, 3), false, false, [&](double u, double v) {
        const glm::dvec2 ring = turn(u), tube = turn(v);
        const glm::dvec3 n(tube.x * ring.x, tube.x * ring.y, tube.y);
        return makeVertex(R * glm::dvec3(ring, 0) + r * n, n, {u, v});
    });
    return mesh;
}

Mesh makeSphere(float radius, int slices, int stacks) {
    Mesh mesh;
    // u = longitude, v = latitude from the south pole (z = -radius) to the north pole.
    appendGrid(mesh, std::max(slices, 3), std::max(stacks, 2), true, true, [&](double u, double v) {
        const glm::dvec2 lon = turn(u);
        const double lat = kPi * (v - 0.5);
        glm::dvec3 n(std::cos(lat) * lon.x, std::cos(lat) * lon.y, std::sin(lat));
        if (v == 0.0 || v == 1.0) n = {0, 0, v == 0.0 ? -1 : 1};  // exact poles
        return makeVertex(double(radius) * n, n, {u, v});
    });
    return mesh;
}

Mesh makeCylinder(float r0, float r1, float height, int slices, int stacks) {
    slices = std::max(slices, 3);
    const double h = height;
    Mesh mesh;
    // The side, GLU-style: the normal of a cone tilts by the slope (r0 - r1) / h; it does not
    // depend on v, so the apex of a cone keeps its slice's slanted normal.
    appendGrid(mesh, slices, std::max(stacks, 1), r0 == 0.0f, r1 == 0.0f, [&](double u, double v) {
        const glm::dvec2 cs = turn(u);
        const double r = r0 + (double(r1) - r0) * v;
        return makeVertex({r * cs.x, r * cs.y, h * v}, {h * cs.x, h * cs.y, double(r0) - r1}, {u, v});
    });
    if (r0 > 0.0f) appendDisk(mesh, r0, 0.0, false, slices);
    if (r1 > 0.0f) appendDisk(mesh, r1, h, true, slices);
    return mesh;
}

Mesh makeTeapot(int pointsPerPatchSide) {
    const int n = std::max(pointsPerPatchSide, 2);
    Mesh mesh;
    mesh.vertices.reserve(size_t(teapot::kPatchCount) * n * n);
    for (int patch = 0; patch < teapot::kPatchCount; ++patch) appendPatch(mesh, patch, n);
    return mesh;
}

Mesh makeModelMesh(int model, int tessellation, int texnumero) {
    const int segments = segmentsOr(tessellation, 32);
    switch (model) {
        case Cube:
        case SecondCube: return makeCube(1.0f, texnumero);  // edge 2; the second's 0.5 is its placement
        case Torus: return makeTorus(0.4f, 0.8f, segments, segments);
        case Sphere: return makeSphere(1.0f, segments, segments);
        // 32 patches: past 64 segments a side the teapot alone would pass 4M vertices.
        case Teapot: return makeTeapot(tessellation > 0 ? std::min(tessellation, 64) + 1 : 14);
        case Cylinder: return makeCylinder(0.3f, 0.3f, 3.0f, segments, segments);
        case Cone: return makeCylinder(0.0f, 0.5f, 3.0f, segments, segments);
        default: return {};
    }
}

size_t modelTriangleCount(int model, int tessellation) {
    const int segments = segmentsOr(tessellation, 32);
    switch (model) {
        case Cube:
        case SecondCube: return 12;
        case Torus: return gridTriangles(std::max(segments, 3), std::max(segments, 3), 0);
        case Sphere: return gridTriangles(std::max(segments, 3), std::max(segments, 2), 2);
        case Teapot: {
            const int points = tessellation > 0 ? std::min(tessellation, 64) + 1 : 14;
            // One quad a patch: some patches' corners then meet in other ways too.
            if (points <= 2) return makeTeapot(points).indices.size() / 3;
            static const int collapsed = collapsedPatchEdges();
            const size_t side = size_t(points) - 1;
            return teapot::kPatchCount * 2 * side * side - collapsed * side;
        }
        case Cylinder: return gridTriangles(std::max(segments, 3), std::max(segments, 1), 0) + 2 * size_t(std::max(segments, 3));
        case Cone: return gridTriangles(std::max(segments, 3), std::max(segments, 1), 1) + size_t(std::max(segments, 3));
        default: return 0;
    }
}

glm::mat4 modelPlacement(int model) {
    const glm::mat4 identity(1.0f);
    switch (model) {
        case Teapot: {
            // As the course's matrix stack: rotate, then translate, then scale, each applied to
            // the current matrix, so a point is scaled first. The data's z in [0, 3.15]
            // becomes [0, 1.575], then [-0.5, 1.075], then the rotation (-90 about x, which
            // takes +z to +y) stands it up: lid toward +y, spout toward +x, about centred.
            glm::mat4 m = glm::rotate(identity, glm::radians(-90.0f), glm::vec3(1, 0, 0));
            m = glm::translate(m, glm::vec3(0, 0, -0.5f));
            return glm::scale(m, glm::vec3(0.5f));
        }
        case SecondCube: return glm::scale(identity, glm::vec3(0.5f));
        case Cylinder:
        case Cone: return glm::translate(identity, glm::vec3(0, 0, -1.5f));  // centred on the origin
        default: return identity;
    }
}

bool modelIsConvex(int model) {
    return model == Cube || model == SecondCube || model == Sphere || model == Cylinder || model == Cone;
}

const char* modelName(int model) {
    static const char* const kNames[ModelCount] = {"cube",        "torus",    "sphere", "teapot",
                                                   "second cube", "cylinder", "cone"};
    return model >= 0 && model < ModelCount ? kNames[model] : "unknown";
}

}  // namespace tp3
