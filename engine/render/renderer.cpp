#include "render/renderer.h"
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include "gpu/check.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/rendering.h"
#include "render/first_draws.h"
#include "render/pass_shape.h"
#include "render/scene_resources.h"
#include "render/shader_sets.h"
#include "render/visibility.h"
#include "scene/camera.h"

namespace tp3 {

void createRenderer(Renderer& r, Context& ctx, VkFormat colourFormat, uint32_t framesInFlight,
                    const RendererOptions& options) {
    r.ctx = &ctx;
    r.colourFormat = colourFormat;
    r.options = options;
    try {
        if (!ctx.features.geometryShader) {
            std::printf("%s has no geometry shader: Lambert's face normal comes from derivatives\n",
                        ctx.properties.deviceName);
            std::fflush(stdout);
        }
        r.wireframe = drawnWireframe(ctx, options.wireframe);
        if (r.wireframe != WireframeStyle::PolygonLines && options.wireframe == WireframeStyle::Auto) {
            std::printf("%s: the wireframe is drawn as %s (its polygon-mode lines are slow)\n",
                        ctx.properties.deviceName, wireframeStyleName(r.wireframe));
            std::fflush(stdout);
        }
        r.pipelineCache = openPipelineCache(ctx, options.pipelineCachePath);
        r.setLayout = createSceneSetLayout(ctx);
        // One slot more than the frames in flight: the off-screen first draws' (warmFrame).
        const uint32_t slotCount = framesInFlight + 1;
        r.warmSlot = framesInFlight;
        createLayers(ctx, r.layers, slotCount);
        if (!r.layers.supported)
            std::printf("%s cannot store from fragment shaders: transparent texels are drawn by two "
                        "blended passes, exact on convex models only\n",
                        ctx.properties.deviceName);
        r.layout = createScenePipelineLayout(ctx, r.setLayout, r.layers.setLayout);
        r.pool = createScenePool(ctx, slotCount);
        const std::vector<std::vector<uint32_t>> spirv = builtShaderSpirv();
        r.drawnBefore = openDrawnBefore(drawnBeforePath(options.pipelineCachePath),
                                        drawnBeforeIdentity(ctx.properties, spirv));
        r.overlays = buildOverlays(ctx, r.layout, colourFormat, spirv.at(3), spirv.at(4));
        r.layersResolve = buildLayersResolve(ctx, r.layers, r.layout, colourFormat, spirv.at(11), spirv.at(7));
        createLens(ctx, r.lens, r.setLayout, framesInFlight);
        r.lensShaders = buildLensShaders(ctx, r.lens, r.layout, colourFormat, r.pipelineCache.cache, spirv.at(6),
                                         spirv.at(8), spirv.at(9), false);
        PipelineSettings settings;
        settings.shading = options.shading;
        settings.guards = options.guards;
        settings.warmFirst = options.shading == Shading::Hybrid && warmDrawsOn(r);
        settings.maxVariants = options.shading == Shading::Hybrid ? options.maxVariants : 0;
        settings.framesInFlight = framesInFlight;
        initModelPipelines(r, spirv, settings, r.modelPipelines);
        // The fallbacks exist before the first key press (the window builds them after its
        // first frame, warmUp).
        if (options.shading == Shading::Hybrid && options.uberAtCreation) buildUberPipelines(r, r.modelPipelines);
        createSceneResources(r, slotCount);
    } catch (...) {
        destroyRenderer(r);
        throw;
    }
}

void destroyRenderer(Renderer& r) {
    if (!r.ctx) return;
    Context& ctx = *r.ctx;
    VkDevice dev = ctx.device;
    vkDeviceWaitIdle(dev);
    destroyModelPipelines(ctx, r.modelPipelines);  // waits for the workers first
    destroyOffscreenTarget(ctx, r.warmTarget);
    destroyFrameCommands(ctx, r.warmCommands);
    destroySceneResources(r);
    closePipelineCache(ctx, r.pipelineCache);
    saveDrawnBefore(r.drawnBefore);
    destroyOverlays(ctx, r.overlays);
    destroyLayersResolve(ctx, r.layersResolve);
    destroyLayers(ctx, r.layers);
    destroyLensShaders(ctx, r.lensShaders);
    destroyLens(ctx, r.lens);
    if (r.pool) vkDestroyDescriptorPool(dev, r.pool, nullptr);
    if (r.layout) vkDestroyPipelineLayout(dev, r.layout, nullptr);
    if (r.setLayout) vkDestroyDescriptorSetLayout(dev, r.setLayout, nullptr);
    r = Renderer{};
}

std::vector<std::string> builtPipelines(const Renderer& r) {
    std::vector<std::string> lines;
    for (const PipelineKey& k : r.modelPipelines.built) lines.push_back(describe(k));
    return lines;
}

int retireAllButTheFrames(Renderer& r) {
    const ModelPipelines& m = r.modelPipelines;
    return retireVariantsButTheFrames(r.modelPipelines) +
           retireAllButTheLatest(r.meshes, r.meshUse, m.frame, m.settings.framesInFlight);
}

FramePlan prepareFrame(Renderer& r, const State& asked) {
    const State s = asDrawnHere(r, asked);
    // An off-screen first draw is not a frame: the clock that destroys evicted pipelines once
    // no frame in flight can use them counts the frames only.
    if (!r.warming) beginFramePipelines(*r.ctx, r.modelPipelines);
    FramePlan plan;
    // First what can fail on bad input (a texture file), so that nothing changes then.
    const Image& texture = textureFor(r, s.varsUnif.texnumero);
    plan.textureView = texture.view;
    // No texture: the white texel, fetched by the über shader only, and nearest is all it
    // needs (llvmpipe compiles the fetch for the sampler: trilinear or anisotropic would cost
    // every fragment 8 or more fetches of the same white).
    plan.sampler = s.varsUnif.texnumero == TextureNone ? r.whiteSampler
                   : s.anisotropicFiltering            ? r.anisotropicSampler
                                                       : r.sampler;
    const WireframeStyle style = wireframeOf(r, s);
    plan.corners = s.wireframe && style == WireframeStyle::FilledEdges;
    const GpuMesh& mesh = modelMesh(r, s, false, plan.corners);
    plan.mesh = &mesh;
    plan.matrices = computeMatrices(s);
    const glm::mat4 modelView = plan.matrices.view * plan.matrices.model;
    const ViewOfBounds seen = viewOf(mesh.bounds, modelView, s.nearPlane);
    plan.uniforms = packUniforms(s, plan.matrices, seen.eyeExtent);
    // Transparent texels: the opaque layer, then the partly transparent one into per-pixel
    // lists, composited in depth order (render/layers.h); without lists, the inside first (back
    // faces), then the outside blended over it, exact for convex models only. Opaque: the
    // front faces first, then the back faces where one may show (llvmpipe's early depth test
    // then rejects most of their fragments unshaded).
    const Effects effects = effectsOf(s);
    const PassShape passes = passShapeOf(r, s, effects, modelView);
    if (!r.warming && r.modelPipelines.settings.shading == Shading::Hybrid)
        noteFrameVariants(r.modelPipelines, variantKeysFor(r, s, effects, passes));
    // Lines from a geometry stage (render/wireframe.h): the cull mode does not reach them.
    const bool lines = s.wireframe && style == WireframeStyle::GeometryLines;
    auto pipeline = [&](ModelLayer layer) {
        if (!r.warming) ++r.modelPipelines.framePasses;
        return pipelineFor(*r.ctx, r.modelPipelines, effects,
                           {kUberSpecialization, passes.lambert, s.wireframe, layer, style}, &s);
    };
    if (passes.kind == PassShape::Layered) {
        prepareLayers(*r.ctx, r.layers, uint32_t(s.width), uint32_t(s.height), r.options.maxLayerNodes);
        // The opaque layer's front faces before its back faces: where the two meet at a fold
        // of the surface their float depths can be equal, and then the front face wins
        // whatever the triangle order. Between partial faces the lists' key puts the front
        // first. A partial front face bit-equal in depth to an opaque back face (pixels on the
        // fold's edge) fails the partial layer's LESS test and loses: making it win takes the
        // partial layer's front faces drawn apart with LESS_OR_EQUAL, a second draw of the
        // mesh that cost the transparent frames 15-30% on lavapipe, for those few pixels.
        plan.layers = LayersPass{screenRectOf(mesh.bounds, modelView, plan.matrices.projection, s.nearPlane,
                                              {uint32_t(s.width), uint32_t(s.height)}),
                                 uint32_t(r.layers.bands.size() - 1)};
        plan.culls = {VK_CULL_MODE_BACK_BIT, VK_CULL_MODE_FRONT_BIT, VK_CULL_MODE_NONE};
        if (mergedLayers(r, s.wireframe, style)) {
            // The filled wireframe's two layers in one pass (render/layers.h): the partial
            // layer draws the bands after the first only.
            const VkPipeline merged = pipeline(ModelLayer::Merged);
            plan.passes = {merged, merged, plan.layers->bands > 1 ? pipeline(ModelLayer::Partial) : VK_NULL_HANDLE};
            plan.passCount = 2;
            plan.layers->merged = true;
        } else {
            const VkPipeline opaque = pipeline(ModelLayer::Opaque);
            plan.passes = {opaque, opaque, pipeline(ModelLayer::Partial)};
            plan.passCount = 3;
        }
        if (lines) {  // culling keeps no line out: the opaque layer's edges all in one pass
            plan.passes[1] = VK_NULL_HANDLE;
            plan.culls[0] = VK_CULL_MODE_NONE;
        }
    } else if (passes.kind == PassShape::Blended) {
        const VkPipeline blended = pipeline(ModelLayer::Blended);
        plan.passes = {blended, blended, VK_NULL_HANDLE};
        plan.culls = {VK_CULL_MODE_FRONT_BIT, VK_CULL_MODE_BACK_BIT, VK_CULL_MODE_NONE};
        plan.passCount = 2;
        if (lines) {  // culling keeps no line out: every edge once, blended in the mesh's order
            plan.culls[0] = VK_CULL_MODE_NONE;
            plan.passCount = 1;
        }
    } else if (passes.kind == PassShape::Single) {
        plan.passes[0] = pipeline(ModelLayer::All);  // every edge of a wireframe shows, whatever its side
        plan.culls[0] = VK_CULL_MODE_NONE;
        plan.passCount = 1;
    } else {
        const VkPipeline opaque = pipeline(ModelLayer::All);
        plan.passes = {opaque, opaque, VK_NULL_HANDLE};
        plan.culls = {VK_CULL_MODE_BACK_BIT, VK_CULL_MODE_FRONT_BIT, VK_CULL_MODE_NONE};
        plan.passCount = seen.backFacesHidden ? 1 : 2;  // a closed mesh seen from outside hides them
    }
    // The lens, for a model with an exact shape (the teapot has none: its frame shows as drawn).
    const int shape = exactShapeOf(s.model);
    if (shape >= 0 && s.lens != LensFrame) {
        prepareLens(*r.ctx, r.lens, uint32_t(s.width), uint32_t(s.height), r.colourFormat);
        prepareLensPipeline(*r.ctx, r.lens, r.lensShaders, r.pipelineCache.cache);
        plan.lens = lensPassOf(s, exactPipelineFor(*r.ctx, r.lensShaders, r.pipelineCache.cache, shape), shape);
        r.lens.lastDrawn = r.modelPipelines.frame;
    } else {
        releaseIdleLens(*r.ctx, r.lens, r.modelPipelines.frame, r.modelPipelines.settings.framesInFlight);
    }
    return plan;
}

namespace {

// corners: the mesh's corners one after another (the filled wireframe), not its index buffer.
void bindAndDraw(VkCommandBuffer cmd, VkPipelineLayout layout, const GpuMesh& m, const DrawPush& push,
                 bool corners = false) {
    vkCmdPushConstants(cmd, layout,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof push, &push);
    VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, corners ? &m.corners.buffer : &m.vertices.buffer, &zero);
    if (corners) {
        vkCmdDraw(cmd, m.cornerCount, 1, 0, 0);
    } else if (m.indices.buffer) {
        vkCmdBindIndexBuffer(cmd, m.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, m.count, 1, 0, 0, 0);
    } else {
        vkCmdDraw(cmd, m.count, 1, 0, 0);
    }
}

// keepDepth: a later rendering (the next band of the lists) loads the depth, or a copy reads it
// (a merged frame's: render/layers.h).
void beginSceneRendering(VkCommandBuffer cmd, const State& s, const RenderTarget& t, bool keepDepth) {
    transitionImage(cmd, t.colour, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, 0},
                    {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT});
    const VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    transitionImage(cmd, t.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    {depthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT},
                    {depthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT});

    const VkRenderingAttachmentInfo colour = colourAttachment(
        t.colourView, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE,
        {{s.background.r, s.background.g, s.background.b, s.background.a}});
    const VkRenderingAttachmentInfo depth = depthAttachment(
        t.depthView, VK_ATTACHMENT_LOAD_OP_CLEAR, keepDepth ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE);
    beginRendering(cmd, {{0, 0}, t.extent}, colour, &depth);

    // Negative height: NDC y = +1 at the top row, as in OpenGL, so CCW stays front-facing.
    VkViewport viewport{0, float(t.extent.height), float(t.extent.width), -float(t.extent.height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, t.extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

// A later band of the lists: what the first rendering drew, loaded, the partial layer's
// fragments cut to the band's rows.
void beginBandRendering(VkCommandBuffer cmd, const RenderTarget& t, VkRect2D band) {
    const VkRenderingAttachmentInfo colour =
        colourAttachment(t.colourView, VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_STORE);
    // Stored: the bands after this one load it too.
    const VkRenderingAttachmentInfo depth =
        depthAttachment(t.depthView, VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_STORE);
    beginRendering(cmd, band, colour, &depth);
    VkViewport viewport{0, float(t.extent.height), float(t.extent.width), -float(t.extent.height), 0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &band);
}

// The marker line as a degenerate matrix mapping (1,0,0) to the spot direction at the light.
glm::mat4 markerLineMatrix(const State& s) {
    glm::mat4 m(0.0f);
    m[0] = glm::vec4(s.LightSource.spotDirection, 0.0f);
    m[3] = glm::vec4(glm::vec3(s.LightSource.position) / s.LightSource.position.w, 1.0f);
    return m;
}

void recordScene(Renderer& r, VkCommandBuffer cmd, const State& s, const FramePlan& plan,
                 const RenderTarget& target, uint32_t slotIndex) {
    FrameSlot& slot = r.slots.at(slotIndex);
    const FrameMatrices& m = plan.matrices;
    if (plan.layers) recordLayersClear(cmd, r.layers, *plan.layers);
    // Lists too long for one buffer: the partial layer and the resolve run band by band.
    const uint32_t bands = plan.layers ? plan.layers->bands : 1;
    const bool merged = plan.layers && plan.layers->merged;

    beginSceneRendering(cmd, s, target, bands > 1 || merged);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.layout, 0, 1, &slot.set, 0,
                            nullptr);
    if (s.showAxes || s.showLightMarker)
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.overlays.lines);
    if (s.showAxes) {
        glm::mat4 axes = m.view * glm::scale(rotationMatrix(s), glm::vec3(s.axesLength));
        bindAndDraw(cmd, r.layout, r.axes, {axes, m.projection});
    }
    if (s.showLightMarker) {
        bindAndDraw(cmd, r.layout, r.markerLine, {m.view * markerLineMatrix(s), m.projection});
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.overlays.triangles);
        glm::mat4 at = glm::translate(glm::mat4(1.0f), glm::vec3(s.LightSource.position) /
                                                           s.LightSource.position.w);
        bindAndDraw(cmd, r.layout, r.markerSphere, {m.view * at, m.projection});
    }
    // The model last, so what shows through its transparent texels is already drawn.
    if (plan.layers)
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.layout, 1, 1, &r.layers.set, 0, nullptr);
    const DrawPush model{m.view * m.model, m.projection};
    for (uint32_t i = 0; i < plan.passCount; ++i) {
        if (!plan.passes[i]) continue;  // a pass left out (the geometry-stage wireframe's)
        if (i == 0 || plan.passes[i] != plan.passes[i - 1])
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, plan.passes[i]);
        vkCmdSetCullMode(cmd, plan.culls[i]);
        if (plan.layers && i == kPartialPass && bands > 1) {
            const VkRect2D band = layersBandRect(r.layers, 0);
            vkCmdSetScissor(cmd, 0, 1, &band);
        }
        bindAndDraw(cmd, r.layout, *plan.mesh, model, plan.corners);
    }
    vkCmdEndRendering(cmd);
    if (!plan.layers) return;
    if (merged) recordOpaqueDepthCopy(cmd, r.layers, *plan.layers, target);
    recordLayersResolve(cmd, r.layers, r.layersResolve, *plan.layers, target, slotIndex, 0);
    for (uint32_t b = 1; b < bands; ++b) {
        recordLayersNextBand(cmd, r.layers);
        beginBandRendering(cmd, target, layersBandRect(r.layers, b));
        const VkDescriptorSet sets[2] = {slot.set, r.layers.set};
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.layout, 0, 2, sets, 0, nullptr);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, plan.passes[kPartialPass]);
        vkCmdSetCullMode(cmd, plan.culls[kPartialPass]);
        bindAndDraw(cmd, r.layout, *plan.mesh, model, plan.corners);
        vkCmdEndRendering(cmd);
        recordLayersResolve(cmd, r.layers, r.layersResolve, *plan.layers, target, slotIndex, b);
    }
}

}  // namespace

void recordFrame(Renderer& r, VkCommandBuffer cmd, const State& s, const FramePlan& plan,
                 const RenderTarget& target, uint32_t slotIndex) {
    FrameSlot& slot = r.slots.at(slotIndex);
    bindTexture(r, slot, plan.textureView, plan.sampler);
    writeUniforms(r, slot, plan.uniforms);
    if (!plan.lens) {
        // No lens here (off, or the teapot): no numbers to show.
        if (slotIndex < r.lens.recorded.size()) r.lens.recorded[slotIndex] = false;
        r.lastLensStats.reset();
        recordScene(r, cmd, s, plan, target, slotIndex);
        return;
    }
    // The slot is not in flight: its previous lens frame, if any, has finished.
    if (std::optional<LensStats> previous = readLensStats(*r.ctx, r.lens, slotIndex)) r.lastLensStats = previous;
    recordLensBegin(cmd, r.lens, slotIndex);
    State surfaceOnly = s;
    surfaceOnly.showAxes = surfaceOnly.showLightMarker = false;
    recordScene(r, cmd, surfaceOnly, plan, lensFrameTarget(r.lens), slotIndex);
    recordLensEnd(cmd, r.lens, r.lensShaders, *plan.lens, slot.set, target, slotIndex);
}

std::optional<LensStats> lensStats(Renderer& r, uint32_t slot) { return readLensStats(*r.ctx, r.lens, slot); }

}  // namespace tp3
