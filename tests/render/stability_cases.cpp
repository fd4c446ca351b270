#include "stability_cases.h"
#include <cmath>
#include <sstream>
#include "compare.h"
#include "scene/shapes.h"

namespace tp3::test {
namespace {

// A float a few ulps away from v (toward `to`): light positions whose offsets from a face are
// exactly representable, so N.L is known to the last bit.
float ulpsFrom(float v, float to, int n) {
    for (int i = 0; i < n; ++i) v = std::nextafter(v, to);
    return v;
}

State base(int model) {
    State s = comparisonState(model, kCaseWidth, kCaseHeight);
    return s;
}

// The spot factor made visible: the colour is spot x La x Ma with Ma = 1 and nothing else.
void showSpotFactor(State& s) {
    s.FrontMaterial.ambient = glm::vec4(1, 1, 1, 1);
    s.FrontMaterial.diffuse = glm::vec4(0, 0, 0, 1);
    s.FrontMaterial.specular = glm::vec4(0, 0, 0, 1);
}

bool isBackground(const State& s, const float* p) {
    return p[0] == s.background.r && p[1] == s.background.g && p[2] == s.background.b;
}

// Extra check: no pixel of the object is brighter than `limit` (a highlight that leaks).
std::function<std::string(const State&, const std::vector<float>&)> noBrighterThan(double limit) {
    return [limit](const State& s, const std::vector<float>& rgba) -> std::string {
        for (size_t i = 0; i < rgba.size(); i += 4) {
            const float* p = &rgba[i];
            if (isBackground(s, p)) continue;
            if (p[0] > limit || p[1] > limit || p[2] > limit) {
                std::ostringstream m;
                m << "pixel " << (i / 4) % size_t(s.width) << "," << (i / 4) / size_t(s.width)
                  << " is (" << p[0] << "," << p[1] << "," << p[2] << "), above " << limit;
                return m.str();
            }
        }
        return "";
    };
}

// Extra check with showSpotFactor: every pixel of the object is 0 or 1 (a clean step), except
// under Gouraud, which interpolates the step across triangles.
std::string cleanStep(const State& s, const std::vector<float>& rgba) {
    if (s.varsUnif.typeIllumination == Gouraud) return "";
    for (size_t i = 0; i < rgba.size(); i += 4) {
        const float* p = &rgba[i];
        if (isBackground(s, p)) continue;
        for (int k = 0; k < 3; ++k)
            if (std::abs(p[k]) > 1e-6f && std::abs(p[k] - 1.0f) > 1e-6f) {
                std::ostringstream m;
                m << "pixel " << (i / 4) % size_t(s.width) << "," << (i / 4) / size_t(s.width)
                  << " has spot factor " << p[k] << ", neither 0 nor 1";
                return m.str();
            }
    }
    return "";
}

// The custom meshes are drawn at scale 1 with no rotation: their coordinates are world ones.
State customMeshState() {
    State s = base(Sphere);  // Sphere: its placement is the identity
    s.modelScale = 1.0f;
    return s;
}

std::vector<HardCase> makeCases() {
    std::vector<HardCase> cases;
    std::string group;
    auto add = [&](std::string name, std::string expectation, State s) -> HardCase& {
        HardCase c;
        c.group = group;
        c.name = std::move(name);
        c.expectation = std::move(expectation);
        c.state = s;
        cases.push_back(std::move(c));
        return cases.back();
    };

    group = "Grazing";
    // ---- grazing light: the cube's front face (z = 5) seen face-on, the light far to its
    // left in the face's plane or 4 ulps off it: N.L is about +-5e-8 or exactly 0.
    for (int side : {+1, -1, 0}) {
        State s = base(Cube);
        const float z = side == 0 ? 5.0f : ulpsFrom(5.0f, side > 0 ? 6.0f : 4.0f, 4);
        s.LightSource.position = glm::vec4(-40, 0, z, 1);
        s.LightSource.spotDirection = glm::vec3(1, 0, 0);
        s.LightSource.spotCutoff = 30;
        const char* name = side > 0   ? "GrazingInFront_NdotL_5e-8"
                           : side < 0 ? "GrazingBehind_NdotL_-5e-8"
                                      : "GrazingExact_NdotL_0";
        add(name,
            "N.L within 1e-7 of 0: the diffuse term and the highlight vanish continuously, the "
            "face shows the ambient term under the spot (0.1); as the oracle",
            s);
    }
    {
        State s = base(Sphere);
        s.LightSource.position = glm::vec4(200, 0, 0, 1);
        s.LightSource.spotDirection = glm::vec3(-1, 0, 0);
        s.LightSource.spotCutoff = 10;
        add("GrazingTerminatorOfSphere",
            "the terminator (N.L = 0) crosses the sphere: both sides of it as the oracle", s);
    }

    group = "LightPosition";
    // ---- the light on the surface: exactly at the cube's corner (5,5,5), a vertex, so Gouraud
    // lights a point where the light is (L = 0/0); or in the plane of the front face.
    {
        State s = base(Cube);
        s.LightSource.position = glm::vec4(5, 5, 5, 1);
        s.LightSource.spotCutoff = 180;
        add("LightOnVertex_PointLight",
            "light at a vertex: that point has no light direction (L := 0: no diffuse, no "
            "highlight); its neighbours on the three faces see the light at grazing: 0.1 ambient",
            s);
        s.LightSource.spotDirection = glm::vec3(-1, -1, -1);
        s.LightSource.spotCutoff = 60;
        s.LightSource.spotExponent = 2;
        add("LightOnVertex_Spot",
            "light at a vertex, with a spot: the vertex is 90 degrees off the axis "
            "(cos gamma := 0), outside the cone; no NaN spreads over its triangles",
            s);
    }
    {
        State s = base(Cube);
        s.LightSource.position = glm::vec4(1.3f, -0.7f, 5, 1);
        s.LightSource.spotCutoff = 180;
        s.LightSource.quadraticAttenuation = 0.05f;
        add("LightInFacePlane",
            "light inside the front face's plane: N.L = 0 over the face, the attenuation peaks "
            "at the light; as the oracle",
            s);
    }

    // ---- the light at the eye
    for (bool local : {true, false}) {
        State s = base(Sphere);
        s.LightSource.position = glm::vec4(0, 0, 30, 1);
        s.LightSource.spotDirection = glm::vec3(0, 0, -1);
        s.LightSource.spotCutoff = 20;
        s.LightModel.localViewer = local;
        add(local ? "LightAtEye_LocalViewer" : "LightAtEye",
            "light at the eye: L = O (local viewer) or nearly; the highlight at the centre, as the "
            "oracle",
            s);
    }

    // ---- L = -O in Blinn: a grid facing away from the camera (normal -z), lit from behind
    // along the axis: at its centre vertex L = (0,0,-1) = -O exactly, so L + O = 0.
    for (bool local : {false, true}) {
        State s = customMeshState();
        s.LightSource.position = glm::vec4(0, 0, -20, 1);
        s.LightSource.spotDirection = glm::vec3(0, 0, 1);
        s.LightSource.spotCutoff = 40;
        s.FrontMaterial.shininess = 1;
        s.LightModel.localViewer = local;
        HardCase& c =
            add(local ? "BlinnZeroHalfVector_LocalViewer" : "BlinnZeroHalfVector",
                "L = -O: no half vector, no highlight (H := 0), the limit from around it", s);
        c.mesh = flatGrid(8, 5, 0, glm::vec3(0, 0, -1));
    }

    // ---- the light behind the surface: no highlight may leak through the gate N.L > 0
    {
        State s = base(Cube);
        s.LightSource.position = glm::vec4(0, 0, -20, 1);
        s.LightSource.spotDirection = glm::vec3(0, 0, 1);
        s.LightSource.spotCutoff = 30;
        s.FrontMaterial.shininess = 1;
        HardCase& c = add("LightBehindSurface",
                          "light behind the front face (N.L < 0, and L = -O on the axis): only the "
                          "ambient term under the spot, nothing above 0.1",
                          s);
        c.extra = noBrighterThan(0.1 + 3.0 / 255);
    }

    group = "Exponents";
    // ---- shininess 0, 1e-4, 1e4: a sphere lit from next to the eye, so a ring near its
    // outline has N.L > 0 but R.O <= 0 (the base of pow is 0 there).
    for (float shininess : {0.0f, 1e-4f, 1e4f}) {
        State s = base(Sphere);
        s.LightSource.position = glm::vec4(2, 3, 28, 1);
        s.LightSource.spotDirection = glm::vec3(0, 0, -1);
        s.LightSource.spotCutoff = 30;
        s.FrontMaterial.shininess = shininess;
        const std::string name = shininess == 0  ? "Shininess_0"
                                 : shininess < 1 ? "Shininess_1e-4"
                                                 : "Shininess_1e4";
        add(name,
            "shininess 0 is the limit of shininess -> 0: the highlight is 1 where the specular dot "
            "is > 0 and 0 where it is <= 0 (0^0 := 0 for a clamped cosine); 1e-4 is close to it; "
            "1e4 a pin-point highlight; as the oracle",
            s);
    }

    // ---- spot exponent 0 and 1e4
    for (float exponent : {0.0f, 1e4f}) {
        State s = base(Cube);
        s.LightSource.spotCutoff = 30;
        s.LightSource.spotExponent = exponent;
        add(exponent == 0 ? "SpotExponent_0" : "SpotExponent_1e4",
            "exponent 0: a uniform cone (cos^0 = 1 inside); 1e4: a narrow hot spot (OpenGL) or a "
            "wide ramp (Direct3D, whose outer cone opens to 90 degrees); as the oracle",
            s);
    }

    group = "Cone";
    // ---- cutoff 0, 90 and 180
    {
        State s = base(Cube);
        s.LightSource.spotCutoff = 0;
        showSpotFactor(s);
        HardCase& c = add("Cutoff_0", "an empty cone: the spot vanishes, every factor is 0", s);
        c.extra = noBrighterThan(0.0);
    }
    {
        State s = base(Cube);
        s.LightSource.position = glm::vec4(0, 0, 15, 1);
        s.LightSource.spotDirection = glm::vec3(1, 0, 0);
        s.LightSource.spotCutoff = 90;
        add("Cutoff_90",
            "a half-space (cos 90 degrees exactly 0, not float's -4e-8): the face's right half "
            "lit (Direct3D: the edges meet, a step), as the oracle",
            s);
    }
    {
        State s = base(Cube);
        s.LightSource.spotCutoff = 180;
        add("Cutoff_180", "a point light: the spot factor is 1 everywhere, as the oracle", s);
    }

    // ---- Direct3D with theta_outer = theta_inner: cutoff 0, or a cone so narrow that the two
    // edges are closer than float resolution; exponent 0. The frame shows the spot factor.
    {
        State s = base(Cube);
        s.LightSource.spotCutoff = 0;
        s.LightSource.spotExponent = 0;
        showSpotFactor(s);
        HardCase& c = add("Direct3DEdgesMeet_Cutoff0_Exponent0",
                          "inner = outer at 0 degrees: the 0/0 quotient's limit, a step, and the "
                          "cone is empty: every factor 0",
                          s);
        c.extra = noBrighterThan(0.0);
    }
    {
        State s = base(Cube);
        s.LightSource.position = glm::vec4(0, 0, 105, 1);
        s.LightSource.spotDirection = glm::vec3(0, 0, -1);
        s.LightSource.spotCutoff = 0.5f;
        s.LightSource.spotExponent = 0;
        showSpotFactor(s);
        HardCase& c = add("Direct3DEdgesMeet_Cutoff0.5_Exponent0",
                          "edges 4e-7 apart in cosine (below float resolution): a clean step, each "
                          "factor 0 or 1, a disc as the oracle's",
                          s);
        c.extra = cleanStep;
    }

    // ---- the spot direction: zero (a middle drag through 0) and tiny (both refused by the
    // loader and the drags' validation, so built in code), huge (valid in a state file)
    {
        State s = base(Cube);
        s.LightSource.position = glm::vec4(0, 0, 15, 1);
        s.LightSource.spotDirection = glm::vec3(0);
        s.LightSource.spotCutoff = 90;
        add("SpotDirection_Zero_Cutoff90",
            "no axis with a 90-degree cone: every point lies on the cone's edge (cos gamma = 0 = "
            "cos 90, exactly: float cos gives -4e-8), outside both styles",
            s);
    }
    for (float scale : {0.0f, 1e-30f, 1e30f}) {
        State s = base(Cube);
        s.LightSource.position = glm::vec4(0, 0, 15, 1);
        s.LightSource.spotDirection = scale * glm::vec3(-1, -0.5f, -4);
        s.LightSource.spotCutoff = 30;
        const std::string name = scale == 0  ? "SpotDirection_Zero"
                                 : scale < 1 ? "SpotDirection_1e-30"
                                             : "SpotDirection_1e30";
        add(name,
            scale == 0
                ? "no axis: every point is 90 degrees off it (cos gamma := 0), so the 30-degree "
                  "cone lights nothing; as the oracle"
                : "a direction's length does not matter: the same cone as (-1,-0.5,-4)",
            s);
    }

    group = "Geometry";
    // ---- geometry: zero-area triangles through the geometry shader, broken normals
    {
        State s = base(Sphere);
        s.theta = 25;
        s.phi = 15;
        s.LightSource.spotCutoff = 30;
        HardCase& c = add("DegenerateTriangles",
                          "zero-area triangles (a repeated corner, collinear corners) and slivers: "
                          "Lambert keeps the vertex normal where there is no face normal; nothing "
                          "drawn by them, no NaN, no validation message",
                          s);
        c.mesh = withDegenerateTriangles(makeModelMesh(Sphere, 12));
    }
    {
        State s = base(Sphere);
        s.LightSource.spotCutoff = 30;
        const Mesh broken = withBrokenNormals(makeModelMesh(Sphere, 16));
        add("BrokenNormals",
            "zero normals take (0,0,1) in eye space, non-unit ones (x4, x1e-3, x1e-25, x1e25) are "
            "normalised without underflow or overflow; as the oracle",
            s)
            .mesh = broken;
        s.varsUnif.afficheNormales = true;
        add("BrokenNormals_AsColour",
            "the same normals shown as colours (0.5 + 0.5 N), as the oracle", s)
            .mesh = broken;
    }

    // ---- the camera inside the object
    {
        State s = base(Sphere);
        s.cameraDistance = 2;
        s.perspective = true;
        s.LightModel.localViewer = true;
        s.LightSource.position = glm::vec4(0, 0, -20, 1);
        s.LightSource.spotDirection = glm::vec3(0, 0, 1);
        s.LightSource.spotCutoff = 40;
        s.FrontMaterial.shininess = 5;
        HardCase& c = add("CameraInsideSphere_LightBehind",
                          "the inside of the sphere, lit from behind its far side: L = -O near the "
                          "axis (Blinn's half vector vanishes), as the oracle",
                          s);
        c.bothProjections = false;
    }
    for (bool lightAtEye : {false, true}) {
        // A pyramid with its apex at the eye: a Gouraud vertex at P = 0 (O = normalize(0) with a
        // local viewer; L = 0/0 when the light is there too).
        State s = customMeshState();
        s.perspective = true;
        s.LightModel.localViewer = !lightAtEye;
        s.LightSource.position = lightAtEye ? glm::vec4(0, 0, 30, 1) : glm::vec4(3, 2, 25, 1);
        s.LightSource.spotDirection = glm::vec3(0, 0, -1);
        s.LightSource.spotCutoff = 180;
        s.FrontMaterial.shininess = 5;
        HardCase& c = add(lightAtEye ? "VertexAtEye_LightAtEye" : "VertexAtEye_LocalViewer",
                          lightAtEye ? "the light at a vertex that is at the eye: L := 0 there"
                                     : "a vertex at the eye: O := (0,0,1) there (a local viewer "
                                       "has no direction to itself); clipped, no NaN spreads",
                          s);
        c.mesh = pyramid(glm::vec3(0, 0, 30), 5, 20);
    }

    // ---- near and far planes cutting the object
    for (bool perspective : {true, false}) {
        State s = base(Cube);
        s.theta = 25;
        s.phi = 15;
        s.perspective = perspective;
        s.nearPlane = 27;
        s.farPlane = 32;
        s.LightSource.spotCutoff = 30;
        HardCase& c = add(perspective ? "NearFarCut_Perspective" : "NearFarCut_Orthographic",
                          "near and far planes through the cube: its inside shows (N.O < 0), as "
                          "the oracle",
                          s);
        c.bothProjections = false;
    }

    group = "StateExtremes";
    // ---- finite but extreme values: a state file can carry all but the zero attenuation
    // (refused by the loader; a State built in code can still have it)
    {
        State s = base(Cube);
        s.LightSource.constantAttenuation = 0;
        s.FrontMaterial.emission = glm::vec4(0.3f, 0.3f, 0.3f, 1);
        add("ZeroAttenuation",
            "attenuation coefficients all 0: 1/0, an infinitely bright light: 1 where it gives "
            "light, the emission 0.3 where it gives none (never inf x 0)",
            s);
    }
    {
        State s = base(Cube);
        s.LightSource.position = glm::vec4(3.4e38f, 0, 3.4e38f, 1);
        s.LightSource.spotDirection = glm::vec3(-1, 0, -1);
        s.LightSource.spotCutoff = 10;
        add("LightAtFloatMax",
            "a light at float max: its distance overflows to inf (0 x inf in the linear term): "
            "a directional light from (1,0,1), its distance counted as 1e15",
            s);
    }
    {
        State s = base(Cube);
        s.LightSource.position = glm::vec4(1e30f, 1e30f, 1e30f, 1);
        s.LightSource.spotDirection = glm::vec3(-1, -1, -1);
        s.LightSource.spotCutoff = 10;
        s.LightSource.linearAttenuation = 0;
        add("LightAt1e30",
            "a light 1e30 away (|toLight|^2 overflows a float): a directional light from (1,1,1)",
            s);
    }
    {
        State s = base(Cube);
        s.LightSource.diffuse = glm::vec4(1e20f, 1e20f, 1e20f, 1);
        s.FrontMaterial.diffuse = glm::vec4(1e20f, 0, 1e20f, 1);
        s.LightSource.specular = glm::vec4(-1e25f, 0, 0, 1);
        s.FrontMaterial.emission = glm::vec4(0.3f, 0.3f, 0.3f, 1);
        add("HugeColours",
            "colours whose products overflow a float (1e40): saturated at 1e9, so outside the cone "
            "0 x light is 0 and the emission shows (0.3), never inf x 0 or inf - inf",
            s);
    }
    for (float huge : {3.4e38f}) {
        State s = base(Sphere);
        s.LightSource.position = glm::vec4(2, 3, 28, 1);
        s.LightSource.spotDirection = glm::vec3(0, 0, -1);
        s.LightSource.spotCutoff = 30;
        s.LightSource.spotExponent = huge;
        s.FrontMaterial.shininess = huge;
        add("Exponents_FloatMax",
            "shininess and spot exponent at float max: a cosine rounded to 1 stays 1 (never "
            "1.0000001^3e38 = inf), the rest 0",
            s);
    }
    {
        State s = base(Cube);
        s.FrontMaterial.diffuse.a = 3;
        s.FrontMaterial.emission = glm::vec4(-2, 0.5f, 2, 1);
        s.LightSource.ambient = glm::vec4(-1, 2, -3, 1);
        add("ColoursOutOfRange",
            "negative and > 1 colours and an alpha of 3: every channel, alpha included, clamped "
            "to [0,1]",
            s);
    }
    return cases;
}

}  // namespace

std::vector<HardCase> hardCases() {
    static const std::vector<HardCase> cases = makeCases();
    return cases;
}

std::vector<std::string> hardCaseGroups() {
    std::vector<std::string> groups;
    for (const HardCase& c : hardCases())
        if (groups.empty() || groups.back() != c.group) groups.push_back(c.group);
    return groups;
}

Mesh flatGrid(int n, float h, float z, const glm::vec3& normal) {
    Mesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float u = float(i) / float(n), v = float(j) / float(n);
            m.vertices.push_back({{-h + 2 * h * u, -h + 2 * h * v, z}, normal, {u, v}});
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n) + 1,
                           d = c + 1;
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    return m;
}

Mesh pyramid(const glm::vec3& apex, float h, float depth) {
    Mesh m;
    const glm::vec3 c[4] = {apex + glm::vec3(-h, -h, -depth), apex + glm::vec3(h, -h, -depth),
                            apex + glm::vec3(h, h, -depth), apex + glm::vec3(-h, h, -depth)};
    for (int k = 0; k < 4; ++k) {
        const glm::vec3 a = c[k], b = c[(k + 1) % 4];
        const glm::vec3 n = glm::normalize(glm::cross(b - a, apex - a));
        const uint32_t first = uint32_t(m.vertices.size());
        m.vertices.push_back({a, n, {0, 0}});
        m.vertices.push_back({b, n, {1, 0}});
        m.vertices.push_back({apex, n, {0.5f, 1}});
        m.indices.insert(m.indices.end(), {first, first + 1, first + 2});
    }
    const uint32_t first = uint32_t(m.vertices.size());
    for (int k = 0; k < 4; ++k) m.vertices.push_back({c[k], {0, 0, -1}, {0, 0}});
    m.indices.insert(m.indices.end(), {first, first + 2, first + 1, first, first + 3, first + 2});
    return m;
}

Mesh withDegenerateTriangles(const Mesh& base) {
    Mesh m = base;
    const size_t triangles = base.indices.size() / 3;
    for (size_t t = 0; t < triangles; ++t) {
        const uint32_t a = base.indices[3 * t], b = base.indices[3 * t + 1],
                       c = base.indices[3 * t + 2];
        const Vertex& va = base.vertices[a];
        const Vertex& vb = base.vertices[b];
        const Vertex& vc = base.vertices[c];
        Vertex mid = va;
        mid.position = 0.5f * (va.position + vb.position);
        Vertex sliver = mid;
        sliver.position = mid.position + 1e-4f * (vc.position - mid.position);
        const uint32_t im = uint32_t(m.vertices.size());
        m.vertices.push_back(mid);
        m.vertices.push_back(sliver);
        m.indices.insert(m.indices.end(), {a, a, b,         // a repeated corner
                                           a, im, b,        // three collinear corners
                                           a, b, im + 1});  // a sliver
    }
    return m;
}

Mesh withBrokenNormals(const Mesh& base) {
    Mesh m = base;
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        glm::vec3& n = m.vertices[i].normal;
        if (i % 5 == 0)
            n = glm::vec3(0);
        else if (i % 3 == 0)
            n *= 4.0f;
        else if (i % 7 == 0)
            n *= 1e-3f;
        else if (i % 11 == 0)
            n *= 1e-25f;
        else if (i % 13 == 0)
            n *= 1e25f;
    }
    return m;
}

}  // namespace tp3::test
