#include "render/renderer.h"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <glm/gtc/matrix_transform.hpp>
#include "gpu/check.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/shaders.h"
#include "gpu/textures.h"
#include "render/overlays.h"
#include "render/visibility.h"
#include "scene/camera.h"
#include "scene/shapes.h"
#include "scene/texture_io.h"

namespace tp3 {
namespace {

VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }

template <class V>
GpuMesh uploadMesh(Context& ctx, const std::vector<V>& vertices, const std::vector<uint32_t>* indices) {
    GpuMesh m;
    m.vertices = createBufferWithData(ctx, vertices.data(), vertices.size() * sizeof(V),
                                      VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    if (indices) {
        m.indices = createBufferWithData(ctx, indices->data(), indices->size() * sizeof(uint32_t),
                                         VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
        m.count = uint32_t(indices->size());
    } else {
        m.count = uint32_t(vertices.size());
    }
    return m;
}

// Binding 4 needs an image even when no texture is chosen.
Image createWhiteTexture(Context& ctx) {
    return createTexture(ctx, {ImageRGBA8{1, 1, {255, 255, 255, 255}}});
}

// The texture of texnumero, loaded, mipmapped and uploaded on first use.
const Image& textureFor(Renderer& r, int texnumero) {
    if (texnumero == TextureNone) return r.whiteTexture;
    auto it = r.textures.find(texnumero);
    if (it != r.textures.end()) return it->second;
    ImageRGBA8 image;
    try {
        image = flipRows(loadTexture(texturePath(texnumero)));
    } catch (const TextureError&) {
        r.refusedTextures.insert(texnumero);
        throw;
    }
    r.refusedTextures.erase(texnumero);
    return r.textures[texnumero] = createTexture(*r.ctx, buildMipChain(image));
}

void bindTexture(Renderer& r, FrameSlot& slot, VkImageView view, VkSampler sampler) {
    if (slot.boundView == view && slot.boundSampler == sampler) return;
    VkDescriptorImageInfo info{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = slot.set;
    w.dstBinding = BindingTexture;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = &info;
    vkUpdateDescriptorSets(r.ctx->device, 1, &w, 0, nullptr);
    slot.boundView = view;
    slot.boundSampler = sampler;
}

void createSlots(Renderer& r, uint32_t count) {
    Context& ctx = *r.ctx;
    const VkDeviceSize align = ctx.properties.limits.minUniformBufferOffsetAlignment;
    const VkDeviceSize sizes[4] = {sizeof(LightSourceStd140), sizeof(MaterialStd140),
                                   sizeof(LightModelStd140), sizeof(VarsUnifStd140)};
    VkDeviceSize offset = 0;
    for (int i = 0; i < 4; ++i) {
        r.blockOffsets[i] = offset;
        r.blockSizes[i] = sizes[i];
        offset = alignUp(offset + sizes[i], align);
    }
    for (uint32_t i = 0; i < count; ++i) {
        FrameSlot slot;
        slot.uniforms = createBuffer(ctx, offset, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
        slot.set = allocateSceneSet(ctx, r.pool, r.setLayout);
        SceneBindings b{slot.uniforms.buffer, {}, {}, r.whiteTexture.view, r.whiteSampler};
        for (int k = 0; k < 4; ++k) {
            b.offsets[k] = r.blockOffsets[k];
            b.sizes[k] = r.blockSizes[k];
        }
        writeSceneSet(ctx, slot.set, b);
        slot.boundView = r.whiteTexture.view;
        slot.boundSampler = r.whiteSampler;
        r.slots.push_back(slot);
    }
}

void writeUniforms(Renderer& r, const FrameSlot& slot, const UniformBlocks& u) {
    auto* base = static_cast<uint8_t*>(slot.uniforms.mapped);
    std::memcpy(base + r.blockOffsets[0], &u.lightSource, sizeof u.lightSource);
    std::memcpy(base + r.blockOffsets[1], &u.frontMaterial, sizeof u.frontMaterial);
    std::memcpy(base + r.blockOffsets[2], &u.lightModel, sizeof u.lightModel);
    std::memcpy(base + r.blockOffsets[3], &u.varsUnif, sizeof u.varsUnif);
}

// The model's mesh as the renderer makes it (the test seam's triangle order included).
Mesh modelMeshData(const Renderer& r, const State& s, int tex) {
    Mesh mesh = makeModelMesh(s.model, s.tessellation, tex);
    if (r.options.reverseTriangles)
        for (size_t i = 0, j = mesh.indices.size() - 3; i < j; i += 3, j -= 3)
            std::swap_ranges(mesh.indices.begin() + i, mesh.indices.begin() + i + 3, mesh.indices.begin() + j);
    return mesh;
}

// keep: one of warmUp's meshes, never released. The others are (render/mesh_cache.h), once no
// frame in flight can draw them: the plan's mesh pointer is recorded before the next prepareFrame.
// corners: the filled wireframe draws it, so its corners are made if they are not yet.
const GpuMesh& modelMesh(Renderer& r, const State& s, bool keep = false, bool corners = false) {
    // The cube's coordinates depend on the texture (die atlas or 0..3); other models ignore it.
    const int tex = (s.model == Cube || s.model == SecondCube) ? s.varsUnif.texnumero : 0;
    auto key = std::make_tuple(s.model, s.tessellation, tex);
    const bool made = !r.meshes.count(key);
    std::optional<Mesh> mesh;
    if (made) {
        mesh = modelMeshData(r, s, tex);
        GpuMesh& m = r.meshes[key] = uploadMesh(*r.ctx, mesh->vertices, &mesh->indices);
        m.bounds = boundsOf(*mesh);
    }
    GpuMesh& m = r.meshes.at(key);
    if (corners && !m.corners.buffer) {
        if (!mesh) mesh = modelMeshData(r, s, tex);
        const std::vector<Vertex> c = cornersOf(*mesh);
        m.corners = createBufferWithData(*r.ctx, c.data(), c.size() * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        m.cornerCount = uint32_t(c.size());
    }
    r.meshUse.latestCorners = corners ? key : MeshKey{-1, -1, -1};
    useMesh(*r.ctx, r.meshes, r.meshUse, key, r.modelPipelines.frame, r.modelPipelines.framesInFlight, keep, made);
    return m;
}

// A layered plan's passes: the opaque layer's front faces, its back faces, the partial layer.
constexpr uint32_t kPartialPass = 2;

// corners: the mesh's corners one after another (the filled wireframe), not its index buffer.
void bindAndDraw(VkCommandBuffer cmd, VkPipelineLayout layout, const GpuMesh& m, const DrawPush& push,
                 bool corners = false) {
    vkCmdPushConstants(cmd, layout,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT |
                           VK_SHADER_STAGE_FRAGMENT_BIT,
                       0, sizeof push, &push);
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

// keepDepth: a later rendering (the next band of the lists) loads the depth.
void beginRendering(VkCommandBuffer cmd, const State& s, const RenderTarget& t, bool keepDepth) {
    transitionImage(cmd, t.colour, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    const VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    transitionImage(cmd, t.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depthStages,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, depthStages,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);

    VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    colour.imageView = t.colourView;
    colour.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colour.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colour.clearValue.color = {{s.background.r, s.background.g, s.background.b, s.background.a}};
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = t.depthView;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = keepDepth ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, t.extent};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &colour;
    info.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &info);

    // Negative height: NDC y = +1 at the top row, as in OpenGL, so CCW stays front-facing.
    VkViewport viewport{0, float(t.extent.height), float(t.extent.width),
                        -float(t.extent.height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, t.extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

// A later band of the lists: what the first rendering drew, loaded, the partial layer's
// fragments cut to the band's rows.
void beginBandRendering(VkCommandBuffer cmd, const RenderTarget& t, VkRect2D band) {
    VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    colour.imageView = t.colourView;
    colour.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colour.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = t.depthView;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;  // the bands after this one load it too
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = band;
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &colour;
    info.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &info);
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

void destroyOverlays(Context& ctx, OverlayPipelines& o) {
    for (VkPipeline p : {o.lines, o.triangles})
        if (p) vkDestroyPipeline(ctx.device, p, nullptr);
    for (VkShaderModule s : {o.vertex, o.fragment})
        if (s) vkDestroyShaderModule(ctx.device, s, nullptr);
    o = OverlayPipelines{};
}

OverlayPipelines buildOverlays(const Renderer& r, const std::vector<uint32_t>& vertex,
                               const std::vector<uint32_t>& fragment) {
    Context& ctx = *r.ctx;
    OverlayPipelines o;
    try {
        o.vertex = createShaderModule(ctx, vertex);
        o.fragment = createShaderModule(ctx, fragment);
        PipelineDesc d;
        d.vertex = o.vertex;
        d.fragment = o.fragment;
        d.vertexLayout = VertexLayout::Coloured;
        d.colourFormat = r.colourFormat;
        d.depthFormat = kDepthFormat;
        d.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
        o.lines = createGraphicsPipeline(ctx, r.layout, d);
        d.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        o.triangles = createGraphicsPipeline(ctx, r.layout, d);
    } catch (...) {
        destroyOverlays(ctx, o);
        throw;
    }
    return o;
}

// The model pipelines' settings, from one ModelPipelines or recipe to another (the renderer's
// into a reload's recipe, the recipe into the new set's): the same fields every way.
template <class From, class To>
void copyPipelineSettings(const From& from, To& to) {
    to.shading = from.shading;
    to.guards = from.guards;
    to.warmFirst = from.warmFirst;
    to.maxVariants = from.maxVariants;
    to.framesInFlight = from.framesInFlight;
    to.beforeBuild = from.beforeBuild;
}

// An empty set of model pipelines over new modules, into m (so that the caller can destroy
// what was made when a later module fails).
void initModelPipelines(const Renderer& r, const std::vector<std::vector<uint32_t>>& spirv,
                        const ModelPipelines& like, ModelPipelines& m) {
    Context& ctx = *r.ctx;
    m = ModelPipelines{};
    copyPipelineSettings(like, m);
    m.sources.layout = r.layout;
    m.sources.colourFormat = r.colourFormat;
    m.sources.depthFormat = kDepthFormat;
    m.sources.fillModeNonSolid = ctx.features.fillModeNonSolid;
    m.sources.cache = r.pipelineCache.cache;
    m.sources.vertex = createShaderModule(ctx, spirv.at(0));
    // A geometry stage's module needs the feature; without it Lambert uses derivatives.
    if (ctx.features.geometryShader) m.sources.geometry = createShaderModule(ctx, spirv.at(1));
    if (r.wireframe == WireframeStyle::GeometryLines) m.sources.lineGeometry = createShaderModule(ctx, spirv.at(10));
    m.sources.fragment = createShaderModule(ctx, spirv.at(2));
    m.sources.partialFragment = createShaderModule(ctx, spirv.at(5));
}

// The passes of the transparent-texel mode: the two layers, or two blended passes where the
// device cannot keep lists (or not for a frame that large).
std::vector<ModelLayer> transparentLayers(const Renderer& r) {
    if (r.layers.supported) return {ModelLayer::Opaque, ModelLayer::Partial, ModelLayer::Blended};
    return {ModelLayer::Blended};
}

// The styles the wireframe may be drawn in here.
std::vector<WireframeStyle> wireframeStyles(const Renderer& r) {
    if (r.wireframe == WireframeStyle::PerModel) return {WireframeStyle::PolygonLines, WireframeStyle::FilledEdges};
    return {r.wireframe};
}

// Every über stage layout (geometry stage, wireframe, each transparency pass): the fallbacks
// hybrid draws with while a variant is built, so no key makes one on its frame, and what a
// reload checks links, so a broken geometry or layer variant is found at once.
void buildUberPipelines(const Renderer& r, ModelPipelines& m) {
    for (bool lambert : {false, true}) {
        if (lambert && !r.ctx->features.geometryShader) continue;
        for (bool wireframe : {false, true})
            for (WireframeStyle style : wireframe ? wireframeStyles(r) : std::vector{WireframeStyle::PolygonLines}) {
                pipelineForKey(*r.ctx, m, {kUberSpecialization, lambert, wireframe, ModelLayer::All, style});
                for (ModelLayer layer : transparentLayers(r))
                    pipelineForKey(*r.ctx, m, {kUberSpecialization, lambert, wireframe, layer, style});
            }
    }
}

}  // namespace

const std::vector<std::string>& shaderStageNames() {
    static const std::vector<std::string> names{"model.vert",         "model.geom",      "model.frag",
                                                "line.vert",          "line.frag",       "model_partial.frag",
                                                "fullscreen.vert",    "layers_resolve.frag",
                                                "exact.frag",         "lens.frag",       "model_lines.geom"};
    return names;
}

std::vector<std::vector<uint32_t>> builtShaderSpirv() {
    std::vector<std::vector<uint32_t>> spirv;
    for (const std::string& name : shaderStageNames())
        spirv.push_back(readSpirv(spirvDirectory() + "/" + name + ".spv"));
    return spirv;
}

ShaderSetRecipe shaderSetRecipe(const Renderer& r, const State* current) {
    const ModelPipelines& m = r.modelPipelines;
    ShaderSetRecipe recipe;
    copyPipelineSettings(m, recipe);
    // Every über stage layout, plus what was in use, except in hybrid mode: there the current
    // frame's variants only, the others made again by the workers as frames ask for them.
    // Rebuilding a long session's variants here froze the window (the hybrid soak: 7 s for 152
    // variants).
    if (m.shading != Shading::Hybrid) {
        for (const auto& [key, p] : m.ready) recipe.keep.push_back(key);
    } else if (current) {
        recipe.keep = variantKeysOf(r, *current);
        recipe.current = *current;
    }
    return recipe;
}

std::unique_ptr<ShaderSet> buildShaderSet(const Renderer& r, const ShaderSetRecipe& recipe,
                                          const std::vector<std::vector<uint32_t>>& spirv) {
    if (spirv.size() != shaderStageNames().size())
        throw std::invalid_argument("replaceShaders: one SPIR-V blob per stage is needed");
    Context& ctx = *r.ctx;
    auto set = std::make_unique<ShaderSet>();
    try {
        set->overlays = buildOverlays(r, spirv.at(3), spirv.at(4));
        set->resolve = buildLayersResolve(ctx, r.layers, r.layout, r.colourFormat, spirv.at(6), spirv.at(7));
        // The lens's pipelines now too (pipelinesNow): a broken exact.frag or lens.frag is found
        // by the reload, not by the next frame that turns the lens on.
        set->lens = buildLensShaders(ctx, r.lens, r.layout, r.colourFormat, r.pipelineCache.cache, spirv.at(6),
                                     spirv.at(8), spirv.at(9), true);
        ModelPipelines like;
        copyPipelineSettings(recipe, like);
        initModelPipelines(r, spirv, like, set->model);
        for (const PipelineKey& key : recipe.keep) pipelineForKey(ctx, set->model, key);
        buildUberPipelines(r, set->model);
        set->current = recipe.current;
    } catch (...) {
        destroyShaderSet(ctx, *set);
        throw;
    }
    return set;
}

void destroyShaderSet(Context& ctx, ShaderSet& set) {
    destroyModelPipelines(ctx, set.model);
    destroyOverlays(ctx, set.overlays);
    destroyLayersResolve(ctx, set.resolve);
    destroyLensShaders(ctx, set.lens);
}

namespace {

// The renderer's pipelines and the set's change places (moves only).
void swapShaderSet(Renderer& r, ShaderSet& set) {
    std::swap(r.modelPipelines, set.model);
    std::swap(r.overlays, set.overlays);
    std::swap(r.layersResolve, set.resolve);
    std::swap(r.lensShaders, set.lens);
}

}  // namespace

bool warmShaderSetStep(Renderer& r, ShaderSet& set, const State& like) {
    if (!warmDrawsOn(r) || set.model.shading == Shading::Specialized) return false;
    const std::vector<State> states = warmUpStates(r, like);
    const bool current = set.warmed == states.size() && set.current;  // last, with its variants
    if (set.warmed >= states.size() && !current) return false;
    swapShaderSet(r, set);
    r.modelPipelines.uberOnly = !current;
    try {
        warmFrame(r, current ? *set.current : states[set.warmed]);
    } catch (...) {
        r.modelPipelines.uberOnly = false;
        swapShaderSet(r, set);
        throw;
    }
    r.modelPipelines.uberOnly = false;
    swapShaderSet(r, set);
    ++set.warmed;
    return true;
}

void installShaderSet(Renderer& r, ShaderSet& set) {
    Context& ctx = *r.ctx;
    swapShaderSet(r, set);
    // The previous set's workers (idle-priority ones may get no core for seconds on a busy
    // machine) finish unwaited, with the modules they read, their pipelines destroyed then.
    handOverWorkers(set.model, r.modelPipelines);
    destroyShaderSet(ctx, set);  // the previous pipelines
}

void replaceShaders(Renderer& r, const std::vector<std::vector<uint32_t>>& spirv) {
    finishBuilding(*r.ctx, r.modelPipelines);  // no worker still builds from the old modules
    std::unique_ptr<ShaderSet> set = buildShaderSet(r, shaderSetRecipe(r), spirv);
    try {
        while (warmShaderSetStep(r, *set, State{})) {}
    } catch (...) {
        destroyShaderSet(*r.ctx, *set);
        throw;
    }
    installShaderSet(r, *set);
}

std::vector<std::string> builtPipelines(const Renderer& r) {
    std::vector<std::string> lines;
    for (const PipelineKey& k : r.modelPipelines.built) lines.push_back(describe(k));
    return lines;
}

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
        r.overlays = buildOverlays(r, spirv.at(3), spirv.at(4));
        r.layersResolve = buildLayersResolve(ctx, r.layers, r.layout, colourFormat, spirv.at(6), spirv.at(7));
        createLens(ctx, r.lens, r.setLayout, framesInFlight);
        r.lensShaders = buildLensShaders(ctx, r.lens, r.layout, colourFormat, r.pipelineCache.cache, spirv.at(6),
                                         spirv.at(8), spirv.at(9), false);
        ModelPipelines like;
        like.shading = options.shading;
        like.guards = options.guards;
        like.warmFirst = options.shading == Shading::Hybrid && warmDrawsOn(r);
        like.maxVariants = options.shading == Shading::Hybrid ? options.maxVariants : 0;
        like.framesInFlight = framesInFlight;
        initModelPipelines(r, spirv, like, r.modelPipelines);
        // The fallbacks exist before the first key press (the window builds them after its
        // first frame, warmUp).
        if (options.shading == Shading::Hybrid && options.uberAtCreation) buildUberPipelines(r, r.modelPipelines);
        r.whiteTexture = createWhiteTexture(ctx);
        r.whiteSampler = createTextureSampler(ctx, TextureFilter::Nearest);
        r.sampler = createTextureSampler(ctx, TextureFilter::Trilinear);
        r.anisotropicSampler = createTextureSampler(ctx, TextureFilter::Anisotropic);
        createSlots(r, slotCount);
        r.axes = uploadMesh(ctx, makeAxes(1.0f), nullptr);
        r.markerSphere = uploadMesh(ctx, makeMarkerSphere(0.5f, {1.0f, 1.0f, 0.6f}), nullptr);
        const glm::vec3 yellow(1, 1, 0);
        r.markerLine = uploadMesh(
            ctx, std::vector<ColouredVertex>{{{0, 0, 0}, yellow}, {{1, 0, 0}, yellow}}, nullptr);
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
    for (auto& [key, mesh] : r.meshes) destroyMesh(ctx, mesh);
    destroyRetiredMeshes(ctx, r.meshUse);
    destroyMesh(ctx, r.axes);
    destroyMesh(ctx, r.markerSphere);
    destroyMesh(ctx, r.markerLine);
    for (auto& slot : r.slots) destroyBuffer(ctx, slot.uniforms);
    for (VkSampler sampler : {r.whiteSampler, r.sampler, r.anisotropicSampler})
        if (sampler) vkDestroySampler(dev, sampler, nullptr);
    destroyImage(ctx, r.whiteTexture);
    for (auto& [n, texture] : r.textures) destroyImage(ctx, texture);
    closePipelineCache(ctx, r.pipelineCache);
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

void prepareTexture(Renderer& r, int texnumero) { (void)textureFor(r, texnumero); }

bool warmDrawsOn(const Renderer& r) {
    return r.options.warmDraws && r.ctx && r.ctx->properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

void warmFrame(Renderer& r, const State& s) {
    Context& ctx = *r.ctx;
    const auto start = std::chrono::steady_clock::now();
    // Small: llvmpipe's code does not depend on the target's size, only on its formats.
    if (!r.warmTarget.colour.image) r.warmTarget = createOffscreenTarget(ctx, {16, 16}, r.colourFormat);
    if (!r.warmCommands.cmd) createFrameCommands(ctx, r.warmCommands);
    // The plan of the frame itself (its size: the same passes, culls and layers), without the
    // lens: the lens draws the frame into an image of the same formats, so the model's code is
    // the same, and the lens's own images, numbers and per-slot records stay the window's.
    State w = s;
    w.lens = LensFrame;
    const std::optional<LensStats> lensNumbers = r.lastLensStats;
    FramePlan plan = prepareWarmPlan(r, w, r.warmTarget.colour.extent);
    VkCommandBuffer cmd = beginFrameCommands(r.warmCommands);
    recordFrame(r, cmd, w, plan, renderTargetOf(r.warmTarget), r.warmSlot);
    submitAndWait(ctx, r.warmCommands);
    r.lastLensStats = lensNumbers;
    ++r.warmFrames;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // A slow one is remembered for a while (Mesa's cache cold, the next is likely slow too),
    // then forgotten as quick ones follow: the expected cost errs on the long side.
    r.warmDrawSeconds = std::max(seconds, r.warmDrawSeconds * 0.75);
}

FramePlan prepareWarmPlan(Renderer& r, const State& s, VkExtent2D small) {
    r.warming = true;
    FramePlan plan;
    try {
        plan = prepareFrame(r, s);
    } catch (...) {
        r.warming = false;
        throw;
    }
    r.warming = false;
    // The resolve over the whole small target: the frame's own rectangle (the model's, at the
    // frame's size) mostly falls outside it, and a resolve cut to nothing is never first
    // drawn, so the key that first shows transparent texels compiled it on its frame.
    // One band: the frame's own are rows of the frame's size, outside the small target (review
    // F4: render areas outside it; the code compiled is the same for any band).
    if (plan.layered) {
        plan.layersArea = {{0, 0}, small};
        plan.bands = 1;
    }
    return plan;
}

int retireAllButTheFrames(Renderer& r) {
    const ModelPipelines& m = r.modelPipelines;
    return retireVariantsButTheFrames(r.modelPipelines) +
           retireAllButTheLatest(r.meshes, r.meshUse, m.frame, m.framesInFlight);
}

bool warmNextVariant(Renderer& r) {
    ModelPipelines& m = r.modelPipelines;
    collectBuilt(m);
    // The variants frames have asked for; the anticipated ones wait for idle time that can
    // hold their first draw (render/anticipation.h).
    auto it = m.created.begin();
    while (it != m.created.end() && m.speculative.count(it->first)) ++it;
    if (it == m.created.end()) return false;
    // From here prepareFrame picks it for the state that asked.
    warmFrame(r, takeCreated(m, it->first));
    return true;
}

std::vector<State> warmUpStates(const Renderer& r, const State& like) {
    State base = like;
    if (!r.ctx->features.geometryShader) base.lambertByDerivatives = true;
    // Lines and the marker's triangles: the overlays' pipelines are drawn in every warm frame.
    base.showAxes = base.showLightMarker = true;
    std::vector<State> states;
    for (int lambert : {0, 1})
        for (bool wireframe : {false, true})
            for (int t : {int(TextureNone), int(TextureDice), int(TextureCheckerboard)})
                for (int black : {int(BlackTexelBlack), int(BlackTexelTransparent)}) {
                    if (t == TextureNone && black == BlackTexelTransparent) continue;  // opaque then
                    if (t != TextureNone && !r.textures.count(t)) continue;  // its file is unusable
                    State s = base;
                    s.varsUnif.typeIllumination = lambert ? Lambert : Gouraud;
                    s.wireframe = wireframe;
                    s.varsUnif.texnumero = t;
                    s.varsUnif.afficheTexelNoir = black;
                    states.push_back(s);
                }
    return states;
}

WarmUpReport warmUp(Renderer& r, const State& like) {
    WarmUpReport report;
    ModelPipelines& m = r.modelPipelines;
    const int builds = m.mainThreadBuilds;
    for (int t : {TextureDice, TextureCheckerboard}) {
        try {
            prepareTexture(r, t);
        } catch (const TextureError&) {
            // An unusable file: the key that asks for it says so then, and the state stays.
        }
    }
    State base = like;
    if (!r.ctx->features.geometryShader) base.lambertByDerivatives = true;
    for (int model = 0; model < ModelCount; ++model) {
        State s = base;
        s.model = model;
        for (int t : {int(TextureNone), int(TextureDice), int(TextureCheckerboard)}) {
            s.varsUnif.texnumero = t;
            (void)modelMesh(r, s, true);
        }
    }
    if (m.shading != Shading::Specialized) buildUberPipelines(r, m);
    if (m.shading != Shading::Specialized && warmDrawsOn(r)) {
        m.uberOnly = true;  // hybrid: no variant is asked for by these frames
        try {
            for (const State& s : warmUpStates(r, like)) {
                warmFrame(r, s);
                ++report.frames;
            }
        } catch (...) {
            m.uberOnly = false;
            throw;
        }
        m.uberOnly = false;
    }
    report.pipelines = m.mainThreadBuilds - builds;
    return report;
}

WireframeStyle wireframeOf(const Renderer& r, const State& s) {
    if (!s.wireframe) return WireframeStyle::PolygonLines;
    if (r.wireframe != WireframeStyle::PerModel) return r.wireframe;
    auto [it, made] = r.triangleCounts.try_emplace({s.model, s.tessellation}, 0);
    if (made) it->second = makeModelMesh(s.model, s.tessellation).indices.size() / 3;
    return wireframeFor(r.wireframe, it->second);
}

namespace {

// How prepareFrame draws the model: which passes, with which pipelines.
struct PassShape {
    enum Kind { Layered, Blended, Single, FrontThenBack } kind = FrontThenBack;
    bool lambert = false;  // the geometry stage
};

State asDrawnHere(const Renderer& r, const State& asked) {
    State s = asked;
    if (!r.ctx->features.geometryShader) s.lambertByDerivatives = true;  // no other way here
    return s;
}

// A convex model, filled and not mirrored: every pixel has at most one back-face fragment and
// one front-face fragment, the front one nearer, so the two blended passes (back faces, then
// front faces over them) composite its transparent texels exactly, for a third of the lists'
// cost on lavapipe (no partial pass, no resolve: docs/transparency.md). Not a wireframe: its
// lines meet, two of one side at a corner's pixels.
bool twoLayersAtMost(const State& s, const glm::mat4& modelView) {
    return modelIsConvex(s.model) && !s.wireframe && glm::determinant(glm::mat3(modelView)) > 0.0f;
}

// modelView: the frame's (computeMatrices), which the caller has.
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

// s as drawn here (asDrawnHere), its effects and pass shape.
std::vector<PipelineKey> variantKeysFor(const Renderer& r, const State& s, const Effects& effects,
                                        const PassShape& shape) {
    const ModelPipelines& m = r.modelPipelines;
    if (m.shading == Shading::Uber) return {};
    PipelineKey key{specializationOf(effects, m.guards), shape.lambert, s.wireframe, ModelLayer::All,
                    wireframeOf(r, s)};
    std::vector<ModelLayer> layers{ModelLayer::All};
    if (shape.kind == PassShape::Layered) layers = {ModelLayer::Opaque, ModelLayer::Partial};
    if (shape.kind == PassShape::Blended) layers = {ModelLayer::Blended};
    std::vector<PipelineKey> keys;
    for (ModelLayer layer : layers) {
        key.layer = layer;
        keys.push_back(key);
    }
    return keys;
}

}  // namespace

std::vector<PipelineKey> variantKeysOf(const Renderer& r, const State& asked) {
    const State s = asDrawnHere(r, asked);
    const Effects effects = effectsOf(s);
    const FrameMatrices matrices = computeMatrices(s);
    return variantKeysFor(r, s, effects, passShapeOf(r, s, effects, matrices.view * matrices.model));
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
    if (!r.warming && r.modelPipelines.shading == Shading::Hybrid)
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
        const VkPipeline opaque = pipeline(ModelLayer::Opaque);
        plan.passes = {opaque, opaque, pipeline(ModelLayer::Partial)};
        plan.culls = {VK_CULL_MODE_BACK_BIT, VK_CULL_MODE_FRONT_BIT, VK_CULL_MODE_NONE};
        plan.passCount = 3;
        plan.layered = true;
        plan.bands = uint32_t(r.layers.bands.size() - 1);
        plan.layersArea = screenRectOf(mesh.bounds, modelView, plan.matrices.projection, s.nearPlane,
                                       {uint32_t(s.width), uint32_t(s.height)});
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
        plan.lens = s.lens == LensExact ? LensOutput::Exact : LensOutput::Error;
        prepareLens(*r.ctx, r.lens, uint32_t(s.width), uint32_t(s.height), r.colourFormat);
        prepareLensPipeline(*r.ctx, r.lens, r.lensShaders, r.pipelineCache.cache);
        plan.exactPipeline = exactPipelineFor(*r.ctx, r.lensShaders, r.pipelineCache.cache, shape);
        plan.exactPush = exactPushOf(s);
        plan.exactArea = exactAreaOf(shape, s);
        r.lens.lastDrawn = r.modelPipelines.frame;
    } else {
        releaseIdleLens(*r.ctx, r.lens, r.modelPipelines.frame, r.modelPipelines.framesInFlight);
    }
    return plan;
}

namespace {

void recordScene(Renderer& r, VkCommandBuffer cmd, const State& s, const FramePlan& plan,
                 const RenderTarget& target, uint32_t slotIndex) {
    FrameSlot& slot = r.slots.at(slotIndex);
    const FrameMatrices& m = plan.matrices;
    if (plan.layered) recordLayersClear(cmd, r.layers);
    // Lists too long for one buffer: the partial layer and the resolve run band by band.
    const uint32_t bands = plan.layered ? plan.bands : 1;

    beginRendering(cmd, s, target, bands > 1);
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
    if (plan.layered)
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.layout, 1, 1, &r.layers.set, 0, nullptr);
    const DrawPush model{m.view * m.model, m.projection};
    for (uint32_t i = 0; i < plan.passCount; ++i) {
        if (!plan.passes[i]) continue;  // a pass left out (the geometry-stage wireframe's)
        if (i == 0 || plan.passes[i] != plan.passes[i - 1])
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, plan.passes[i]);
        vkCmdSetCullMode(cmd, plan.culls[i]);
        if (plan.layered && i == kPartialPass && bands > 1) {
            const VkRect2D band = layersBandRect(r.layers, 0);
            vkCmdSetScissor(cmd, 0, 1, &band);
        }
        bindAndDraw(cmd, r.layout, *plan.mesh, model, plan.corners);
    }
    vkCmdEndRendering(cmd);
    if (!plan.layered) return;
    recordLayersResolve(cmd, r.layers, r.layersResolve, r.layout, target, plan.layersArea, slotIndex, 0);
    for (uint32_t b = 1; b < bands; ++b) {
        recordLayersNextBand(cmd, r.layers);
        beginBandRendering(cmd, target, layersBandRect(r.layers, b));
        const VkDescriptorSet sets[2] = {slot.set, r.layers.set};
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.layout, 0, 2, sets, 0, nullptr);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, plan.passes[kPartialPass]);
        vkCmdSetCullMode(cmd, plan.culls[kPartialPass]);
        bindAndDraw(cmd, r.layout, *plan.mesh, model, plan.corners);
        vkCmdEndRendering(cmd);
        recordLayersResolve(cmd, r.layers, r.layersResolve, r.layout, target, plan.layersArea, slotIndex, b);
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
    recordLensEnd(cmd, r.lens, r.lensShaders, plan.exactPipeline, slot.set, plan.exactPush, plan.exactArea, s,
                  *plan.lens, target, slotIndex);
}

std::optional<LensStats> lensStats(Renderer& r, uint32_t slot) { return readLensStats(*r.ctx, r.lens, slot); }

}  // namespace tp3
