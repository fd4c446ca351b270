// llvmpipe compiles a pipeline's code at its first draw, keyed on the render state, on the
// queue's thread: a frame that first draws a pipeline waits for it. These draw frames once
// off-screen, into a small target of the frame's formats with a command buffer and frame slot
// of their own, before the frames need them: at start-up (warmUp), for each hybrid variant a
// frame asked for (warmNextVariant), for the lens (warmLens), for a reload's set
// (render/shader_sets.h warmShaderSetStep). Variants made ahead of their key:
// render/anticipation.h. Other devices compile in vkCreateGraphicsPipelines: there none runs.
#pragma once
#include <vector>
#include <vulkan/vulkan.h>
#include "render/renderer.h"

namespace tp3 {

// Whether warm draws run here: options.warmDraws on a CPU device.
bool warmDrawsOn(const Renderer& r);
// Before the first frame: everything a key can need that does not depend on the scene's
// numbers. Both textures decoded and uploaded, every model's mesh at like's tessellation, the
// über pipelines of every pass and stage (geometry stage, wireframe, the transparency layers,
// blended; hybrid and über shading), and with warm draws one off-screen frame per combination
// of those pipelines with each texture and sampler a key can pick (axes and marker drawn, so
// the overlays' pipelines too), so that llvmpipe has compiled what the frames will use.
struct WarmUpReport {
    int pipelines = 0;  // made now
    int frames = 0;     // off-screen frames drawn
};
WarmUpReport warmUp(Renderer& r, const State& like);
// The off-screen frames warmUp draws: each über pass and stage with each texture and sampler,
// the wireframe in like's style and in polygon-mode lines if the renderer draws them (with
// PerModel, from a model drawn so; filled edges from like's model only).
std::vector<State> warmUpStates(const Renderer& r, const State& like);
// Hybrid with warm draws: takes one variant a worker has finished for a frame that asked (not
// an anticipated one), draws that frame once off-screen with it, then lets the frames use it.
// Returns whether it drew (false: nothing was waiting). For the window's idle time, or between
// two unpaced frames.
bool warmNextVariant(Renderer& r);
// What warmNextVariant's first draw will cost, by firstDrawSeconds (nothing waiting: the warm
// guess), for the window's choice of when to take it (tools/window/pacing.h firstDrawNow).
double nextVariantDrawSeconds(Renderer& r);
// What a first draw of these variants will cost: Renderer::warmDrawSeconds where this machine
// has drawn every one of them before (render/drawn_before.h), else coldDrawSeconds if more.
double firstDrawSeconds(const Renderer& r, const std::vector<PipelineKey>& variants);
// Draws s once into the small off-screen target with the pipelines prepareFrame picks; variants:
// those it first draws (none: über's), noted as drawn, their time kept as warm or cold.
void warmFrame(Renderer& r, const State& s, const std::vector<PipelineKey>& variants = {});
// The plan of an off-screen first draw of s into a target of extent small: s's own (its size:
// the same passes, culls and layers), not counted as a frame, its layers resolved over the
// whole small target in one band.
FramePlan prepareWarmPlan(Renderer& r, const State& s, VkExtent2D small);
// The lens's first frame without its costs, for idle time (render/lens_warm.cpp): makes the
// lens pipeline and the exact pipeline of s's model (the ones the frame that turns the lens on
// would make), and with warm draws (warmDrawsOn) draws them once off-screen, into small images
// of a lens of their own (the lens's own images are neither made nor touched): the model's
// frame of s, its exact surface and the lens pass, with s's uniforms, texture and sampler and
// s.lens's output (LensExact if s's lens is off: key l's next), at a size as power-of-two or
// not as s's (llvmpipe's code depends on it). Returns false, doing nothing, where the model has
// no exact shape or this shape was already warmed with these shaders.
bool warmLens(Renderer& r, const State& s);

}  // namespace tp3
