// The renderer's shaders as one set: the model pipelines over their modules, the overlays', the
// lists' resolve and the lens's. Made at creation from the build's SPIR-V, and again by key v
// (live reload): built whole beside the set in use, then swapped in at once, so that a broken
// shader leaves the previous set drawing.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include "render/renderer.h"

namespace tp3 {

// The stages the renderer uses, by file name ("model.vert", "model.geom", "model.frag",
// "line.vert", "line.frag", "model_partial.frag", "fullscreen.vert", "layers_resolve.frag",
// "exact.frag", "lens.frag", "model_lines.geom").
const std::vector<std::string>& shaderStageNames();
// The build's SPIR-V (spirvDirectory()) of every stage of shaderStageNames(), in that order.
std::vector<std::vector<uint32_t>> builtShaderSpirv();

// An empty set of model pipelines with settings over new modules, into m (so that the caller
// can destroy what was made when a later module fails).
void initModelPipelines(const Renderer& r, const std::vector<std::vector<uint32_t>>& spirv,
                        const PipelineSettings& settings, ModelPipelines& m);
// Every über stage layout (geometry stage, wireframe, each transparency pass): the fallbacks
// hybrid draws with while a variant is built, so no key makes one on its frame, and what a
// reload checks links, so a broken geometry or layer variant is found at once.
void buildUberPipelines(const Renderer& r, ModelPipelines& m);

// Live reload (key v): new SPIR-V for every stage of shaderStageNames(), in that order. The
// device must be idle. Builds everything first and swaps only if all of it succeeded, so a
// failure leaves the previous shaders and pipelines in use; throws with the reason.
void replaceShaders(Renderer& r, const std::vector<std::vector<uint32_t>>& spirv);

// The same in steps, so that the window keeps drawing with the previous pipelines meanwhile:
// the recipe is taken on the main thread; the set is built from it on any thread (it reads
// only what the renderer never changes after creation: device, layouts, formats); its über
// pipelines are first drawn off-screen one per call of warmShaderSetStep in the idle time
// between frames; installShaderSet then swaps all of it in at once (the device idle).
struct ShaderSetRecipe {
    PipelineSettings settings;       // the renderer's, as they are
    std::vector<PipelineKey> keep;   // rebuilt too (hybrid: the current frame's variants only)
    std::optional<State> current;    // hybrid: the frame whose variants are kept, drawn last
};
struct ShaderSet {
    OverlayPipelines overlays;
    LayersResolve resolve;
    LensShaders lens;
    ModelPipelines model;
    size_t warmed = 0;  // warmUpStates drawn so far (then the current frame, if kept)
    std::optional<State> current;
    std::string identity;  // its SPIR-V's, for the variants drawn before (render/drawn_before.h)
};
// current (hybrid): the frame on screen, whose variants the set builds and first draws too, so
// that the frames after the swap draw with variants at once rather than with über while the
// workers make them again (the rest of the session's variants come back as frames ask).
ShaderSetRecipe shaderSetRecipe(const Renderer& r, const State* current = nullptr);
// Throws with the reason, having made nothing, if a pipeline cannot be built.
std::unique_ptr<ShaderSet> buildShaderSet(const Renderer& r, const ShaderSetRecipe& recipe,
                                          const std::vector<std::vector<uint32_t>>& spirv);
// One off-screen first draw with the set's pipelines (the renderer's own are untouched);
// false once all are drawn, or where warm draws do not run.
bool warmShaderSetStep(Renderer& r, ShaderSet& set, const State& like);
// Swaps the set in; the previous pipelines are destroyed (no frame may be in flight).
void installShaderSet(Renderer& r, ShaderSet& set);
void destroyShaderSet(Context& ctx, ShaderSet& set);

}  // namespace tp3
