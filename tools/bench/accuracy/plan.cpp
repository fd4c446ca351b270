#include "bench/accuracy/plan.h"
#include <algorithm>
#include <tuple>

namespace tp3::bench {
namespace {

const std::vector<int> kAllModels = {Cube, Torus, Sphere, Teapot, SecondCube, Cylinder, Cone};
const std::vector<int> kLadder = {8, 16, 32, 64, 128, 256};
constexpr Size kMiddle{900, 600};
const std::vector<Size> kResolutionLadder = {{450, 300}, {1800, 1200}};
// The resolution ladder's models: the fragment-bound cube, two smooth curved ones and the
// teapot keep the default run near ten minutes on two cores; the others add no new trend.
const std::vector<int> kLadderModels = {Cube, Torus, Sphere, Teapot};

bool isCube(int model) { return model == Cube || model == SecondCube; }

// Every illumination, specular and spot model for one model and size, over the ladder.
void addCross(std::vector<BenchCase>& plan, int model, const std::vector<int>& ladder, Size size,
              bool allLightModels, std::optional<bool> lambertWay) {
    // The cubes' mesh does not change with the tessellation: measure it once.
    const std::vector<int> segments = isCube(model) ? std::vector<int>{0} : ladder;
    for (int seg : segments)
        for (int illumination : {Lambert, Gouraud, Phong})
            for (bool blinn : {false, true})
                for (bool direct : {false, true}) {
                    if (!allLightModels && (blinn || direct)) continue;
                    const int tess = tessellationFor(model, seg);
                    if (illumination != Lambert) {
                        plan.push_back({model, seg, tess, illumination, false, blinn, direct, size});
                    } else if (lambertWay) {
                        plan.push_back({model, seg, tess, illumination, *lambertWay, blinn, direct, size});
                    } else {
                        plan.push_back({model, seg, tess, illumination, false, blinn, direct, size});
                        // Lambert without a geometry shader costs the same whatever the
                        // specular and spot models: measured with the default lights only.
                        if (!blinn && !direct) plan.push_back({model, seg, tess, illumination, true, blinn, direct, size});
                    }
                }
}

auto sortKey(const BenchCase& c) {
    return std::make_tuple(c.size, c.model, c.segments, c.illumination, c.derivatives, c.blinn, c.direct);
}

}  // namespace

int tessellationFor(int model, int segments) {
    if (isCube(model)) return 0;
    if (model == Teapot) return std::max(segments / 4, 1);
    return segments;
}

std::vector<BenchCase> makePlan(const PlanRequest& r) {
    std::vector<BenchCase> plan;
    const bool custom = !r.models.empty() || !r.segments.empty() || !r.sizes.empty();
    if (custom) {
        const std::vector<int> models = r.models.empty() ? kAllModels : r.models;
        const std::vector<int> ladder = r.segments.empty() ? kLadder : r.segments;
        const std::vector<Size> sizes = r.sizes.empty() ? std::vector<Size>{kMiddle} : r.sizes;
        for (Size size : sizes)
            for (int m : models) addCross(plan, m, ladder, size, true, r.lambertByDerivatives);
    } else if (r.quick) {
        for (int m : {Cube, Torus, Sphere, Teapot}) addCross(plan, m, {8, 32}, kMiddle, true, r.lambertByDerivatives);
        for (Size size : kResolutionLadder) addCross(plan, Sphere, {8, 32}, size, false, r.lambertByDerivatives);
    } else {
        for (int m : kAllModels) addCross(plan, m, kLadder, kMiddle, true, r.lambertByDerivatives);
        for (Size size : kResolutionLadder)
            for (int m : kLadderModels) addCross(plan, m, kLadder, size, false, r.lambertByDerivatives);
    }
    std::sort(plan.begin(), plan.end(), [](const BenchCase& a, const BenchCase& b) { return sortKey(a) < sortKey(b); });
    plan.erase(std::unique(plan.begin(), plan.end(),
                           [](const BenchCase& a, const BenchCase& b) { return sortKey(a) == sortKey(b); }),
               plan.end());
    return plan;
}

const char* modelSlug(int model) {
    static const char* const kSlugs[ModelCount] = {"cube", "torus", "sphere", "teapot",
                                                   "second-cube", "cylinder", "cone"};
    return model >= 0 && model < ModelCount ? kSlugs[model] : "unknown";
}

int modelFromSlug(const std::string& name) {
    for (int m = 0; m < ModelCount; ++m)
        if (name == modelSlug(m)) return m;
    return -1;
}

const char* lightingNameOfRank(int rank) {
    static const char* const kNames[4] = {"lambert", "lambert-derivatives", "gouraud", "phong"};
    return rank >= 0 && rank < 4 ? kNames[rank] : "unknown";
}

int lightingRank(const BenchCase& c) {
    switch (c.illumination) {
        case Lambert: return c.derivatives ? 1 : 0;
        case Gouraud: return 2;
        default: return 3;
    }
}

const char* lightingName(const BenchCase& c) { return lightingNameOfRank(lightingRank(c)); }

State benchState(const BenchCase& c) {
    State s;
    s.model = c.model;
    s.tessellation = c.tessellation;
    s.width = c.size.width;
    s.height = c.size.height;
    s.varsUnif.typeIllumination = c.illumination;
    s.varsUnif.utiliseBlinn = c.blinn;
    s.varsUnif.utiliseDirect = c.direct;
    s.lambertByDerivatives = c.derivatives;
    // Only the model: the axes and the light marker are not what is measured.
    s.showAxes = false;
    s.showLightMarker = false;
    // A three-quarter view: the default one looks down the axis of the cylinder and the cone,
    // which then show only their flat cap. Light, spot and material stay the defaults.
    s.theta = 35.0f;
    s.phi = 25.0f;
    return s;
}

}  // namespace tp3::bench
