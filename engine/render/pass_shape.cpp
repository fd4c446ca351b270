#include "render/pass_shape.h"
#include "scene/camera.h"
#include "scene/shapes.h"

namespace tp3 {
namespace {

// A convex model, filled and not mirrored: every pixel has at most one back-face fragment and
// one front-face fragment, the front one nearer, so the two blended passes (back faces, then
// front faces over them) composite its transparent texels exactly, for a third of the lists'
// cost on lavapipe (no partial pass, no resolve: docs/transparency.md). Not a wireframe: its
// lines meet, two of one side at a corner's pixels.
bool twoLayersAtMost(const State& s, const glm::mat4& modelView) {
    return modelIsConvex(s.model) && !s.wireframe && glm::determinant(glm::mat3(modelView)) > 0.0f;
}

}  // namespace

State asDrawnHere(const Renderer& r, const State& asked) {
    State s = asked;
    if (!r.ctx->features.geometryShader) s.lambertByDerivatives = true;  // no other way here
    return s;
}

PassShape passShapeOf(const Renderer& r, const State& s, const Effects& effects, const glm::mat4& modelView) {
    PassShape shape;
    shape.lambert = effects.illumination == Lambert && !effects.lambertDerivatives;
    // From the effect set, not the raw state: normals as colours fetch no texel and have alpha
    // 1, so their frame is opaque and takes no list pass.
    const bool transparent = effects.textured && effects.blackTexel == BlackTexelTransparent;
    if (transparent && r.options.transparencyLists && !twoLayersAtMost(s, modelView) &&
        layersFit(*r.ctx, r.layers, uint32_t(s.width), uint32_t(s.height)))
        shape.kind = PassShape::Layered;
    else if (transparent)
        shape.kind = PassShape::Blended;
    else if (s.wireframe || !r.options.cullHiddenBackFaces)
        shape.kind = PassShape::Single;  // every edge of a wireframe shows, whatever its side
    return shape;
}

std::vector<PipelineKey> variantKeysFor(const Renderer& r, const State& s, const Effects& effects,
                                        const PassShape& shape) {
    const ModelPipelines& m = r.modelPipelines;
    if (m.settings.shading == Shading::Uber) return {};
    PipelineKey key{specializationOf(effects, m.settings.guards), shape.lambert, s.wireframe, ModelLayer::All,
                    wireframeOf(r, s)};
    std::vector<ModelLayer> layers{ModelLayer::All};
    // The merged layers need the partial layer in a frame cut into bands only.
    if (shape.kind == PassShape::Layered && mergedLayers(r, s.wireframe, key.wireframeStyle))
        layers = r.layers.bands.size() > 2 ? std::vector{ModelLayer::Merged, ModelLayer::Partial}
                                           : std::vector{ModelLayer::Merged};
    else if (shape.kind == PassShape::Layered)
        layers = {ModelLayer::Opaque, ModelLayer::Partial};
    if (shape.kind == PassShape::Blended) layers = {ModelLayer::Blended};
    std::vector<PipelineKey> keys;
    for (ModelLayer layer : layers) {
        key.layer = layer;
        keys.push_back(key);
    }
    return keys;
}

std::vector<PipelineKey> variantKeysOf(const Renderer& r, const State& asked) {
    const State s = asDrawnHere(r, asked);
    const Effects effects = effectsOf(s);
    const FrameMatrices matrices = computeMatrices(s);
    return variantKeysFor(r, s, effects, passShapeOf(r, s, effects, matrices.view * matrices.model));
}

WireframeStyle wireframeOf(const Renderer& r, const State& s) {
    if (!s.wireframe) return WireframeStyle::PolygonLines;
    if (r.wireframe != WireframeStyle::PerModel) return r.wireframe;
    return wireframeFor(r.wireframe, modelTriangleCount(s.model, s.tessellation));
}

bool mergedLayers(const Renderer& r, bool wireframe, WireframeStyle style) {
    return r.layers.depthCopy && wireframe && style == WireframeStyle::FilledEdges;
}

std::vector<ModelLayer> transparentLayers(const Renderer& r, bool merged) {
    if (r.layers.supported && merged) return {ModelLayer::Merged, ModelLayer::Partial, ModelLayer::Blended};
    if (r.layers.supported) return {ModelLayer::Opaque, ModelLayer::Partial, ModelLayer::Blended};
    return {ModelLayer::Blended};
}

std::vector<WireframeStyle> wireframeStyles(const Renderer& r) {
    if (r.wireframe == WireframeStyle::PerModel) return {WireframeStyle::PolygonLines, WireframeStyle::FilledEdges};
    return {r.wireframe};
}

}  // namespace tp3
