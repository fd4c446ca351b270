// How the renderer draws a state's model: which passes (layered lists, two blended passes, one
// pass, or front faces then back faces), with which pipeline keys, and the wireframe's style.
// prepareFrame builds the plan from it; hybrid's variants (and their anticipation) are named
// from it, so that the variants made are the ones the frame draws with.
#pragma once
#include <vector>
#include <glm/glm.hpp>
#include "render/renderer.h"

namespace tp3 {

struct PassShape {
    enum Kind { Layered, Blended, Single, FrontThenBack } kind = FrontThenBack;
    bool lambert = false;  // the geometry stage
};

// The state as drawn here: Lambert by derivatives where the device has no geometry stage.
State asDrawnHere(const Renderer& r, const State& asked);
// s as drawn here; modelView: the frame's (computeMatrices), which the caller has.
PassShape passShapeOf(const Renderer& r, const State& s, const Effects& effects, const glm::mat4& modelView);
// s as drawn here, its effects and pass shape: the variants, one per distinct pass.
std::vector<PipelineKey> variantKeysFor(const Renderer& r, const State& s, const Effects& effects,
                                        const PassShape& shape);
// The variants (specialized keys) of the pipelines prepareFrame draws s with, one per distinct
// pass (two for the transparency layers); none for über shading.
std::vector<PipelineKey> variantKeysOf(const Renderer& r, const State& s);
// The style s's wireframe is drawn in (render/wireframe.h): the renderer's, or with PerModel
// the one for s's model.
WireframeStyle wireframeOf(const Renderer& r, const State& s);
// Whether the transparent-texel layers are drawn in one pass (render/layers.h, LayersPass::merged):
// in the filled wireframe, whose partial layer would shade every triangle's edges again. Not in
// polygon-mode lines: there each edge shared by two triangles is drawn twice in a pass, and the
// opaque layer's early depth test, which a pass that writes the lists loses on llvmpipe, skips the
// second drawing; merged, the teapot's and the torus's frames were no faster (measured 1800x1200).
// A device whose depth cannot be copied out draws them apart (gpu/targets.h depthCopyable).
bool mergedLayers(const Renderer& r, bool wireframe, WireframeStyle style);
// The passes of the transparent-texel mode: the two layers (merged, and the partial layer for
// the bands after the first), or two blended passes where the device cannot keep lists (or not
// for a frame that large).
std::vector<ModelLayer> transparentLayers(const Renderer& r, bool merged);
// The styles the wireframe may be drawn in here.
std::vector<WireframeStyle> wireframeStyles(const Renderer& r);

}  // namespace tp3
