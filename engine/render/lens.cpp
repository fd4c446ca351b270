#include "render/lens.h"
#include <algorithm>
#include <cmath>
#include <cstring>
#include "gpu/check.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/rendering.h"
#include "gpu/shaders.h"
#include "gpu/textures.h"
#include "render/visibility.h"
#include "scene/camera.h"
#include "scene/mesh_bounds.h"

namespace tp3 {
namespace {

constexpr uint32_t kQueriesPerSlot = 3;
constexpr VkDeviceSize kCountsSize = 2 * 256 * sizeof(uint32_t);  // lens.frag's LensCounts

struct LensPush {
    glm::vec4 background;
    int32_t mode;
    uint32_t slot;
};

void writeSet(Context& ctx, const Lens& l) {
    writeDescriptors(ctx, l.set,
                     {imageItem(0, l.frameColour.view, l.sampler), imageItem(1, l.exactColour.view, l.sampler),
                      bufferItem(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, l.stats.buffer)});
}

// A colour image the lens draws into and then reads.
void toShaderRead(VkCommandBuffer cmd, const Image& image) {
    transitionImage(cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                    {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
}

// Its previous content is not needed; the previous frame's lens pass may still read it.
void toAttachment(VkCommandBuffer cmd, VkImage image) {
    transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT |
                         VK_PIPELINE_STAGE_2_COPY_BIT,
                     0},
                    {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT});
}

void beginColourOnly(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent, VkAttachmentLoadOp load,
                     const glm::vec4& clear) {
    beginRendering(cmd, {{0, 0}, extent},
                   colourAttachment(view, load, VK_ATTACHMENT_STORE_OP_STORE, {{clear.r, clear.g, clear.b, clear.a}}));
    const VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

PipelineDesc fullScreen(VkShaderModule vertex, VkShaderModule fragment, VkFormat format, VkPipelineCache cache) {
    PipelineDesc d;
    d.vertex = vertex;
    d.fragment = fragment;
    d.vertexLayout = VertexLayout::None;
    d.depthTest = d.depthWrite = false;
    d.colourFormat = format;
    d.depthFormat = VK_FORMAT_UNDEFINED;
    d.cache = cache;
    return d;
}

}  // namespace

int exactShapeOf(int model) {
    switch (model) {
        case Cube:
        case SecondCube: return 0;  // the second's 0.5 is its placement
        case Sphere: return 1;
        case Torus: return 2;
        case Cylinder: return 3;
        case Cone: return 4;
        default: return -1;
    }
}

ExactPush exactPushOf(const State& s) {
    // As castExact: the float matrices the frame uses, inverted in double.
    const FrameMatrices m = computeMatrices(s);
    const glm::dmat4 modelView = glm::dmat4(m.view) * glm::dmat4(m.model);
    const glm::dmat4 clipToShape = glm::inverse(glm::dmat4(m.projection) * modelView);
    // Window pixel (x, y) to NDC: row 0 at the top is NDC y = +1 (the frame's negative-height
    // viewport), depth unchanged.
    glm::dmat4 pixelToNdc(1.0);
    pixelToNdc[0][0] = 2.0 / std::max(s.width, 1);
    pixelToNdc[1][1] = -2.0 / std::max(s.height, 1);
    pixelToNdc[3][0] = -1.0;
    pixelToNdc[3][1] = 1.0;
    return {glm::mat4(clipToShape * pixelToNdc), glm::mat4(modelView)};
}

VkRect2D exactAreaOf(int shape, const State& s) {
    // The true shapes' boxes in their own coordinates (exact_shapes.glsl): a mesh's vertices may
    // miss the extremes (a torus of 10 segments has no vertex on top of its tube).
    MeshBounds b;
    switch (shape) {
        case 2: b.lo = {-1.2f, -1.2f, -0.4f}, b.hi = {1.2f, 1.2f, 0.4f}; break;
        case 3: b.lo = {-0.3f, -0.3f, 0.0f}, b.hi = {0.3f, 0.3f, 3.0f}; break;
        case 4: b.lo = {-0.5f, -0.5f, 0.0f}, b.hi = {0.5f, 0.5f, 3.0f}; break;
        default: b.lo = glm::vec3(-1.0f), b.hi = glm::vec3(1.0f); break;  // cubes, sphere
    }
    b.centre = 0.5f * (b.lo + b.hi);
    b.radius = glm::length(b.hi - b.centre);
    const FrameMatrices m = computeMatrices(s);
    return screenRectOf(b, m.view * m.model, m.projection, s.nearPlane,
                        {uint32_t(std::max(s.width, 1)), uint32_t(std::max(s.height, 1))});
}

namespace {

// l's descriptor pool and its one set 1 (the frame, the exact surface, the counts), of
// l.setLayout.
void createLensSet(Context& ctx, Lens& l) {
    const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2},
                                           {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
    VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool.maxSets = 1;
    pool.poolSizeCount = 2;
    pool.pPoolSizes = sizes;
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &pool, nullptr, &l.pool));
    VkDescriptorSetAllocateInfo a{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    a.descriptorPool = l.pool;
    a.descriptorSetCount = 1;
    a.pSetLayouts = &l.setLayout;
    VK_CHECK(vkAllocateDescriptorSets(ctx.device, &a, &l.set));
}

}  // namespace

void createLens(Context& ctx, Lens& l, VkDescriptorSetLayout sceneSet, uint32_t slots) {
    VkDescriptorSetLayoutBinding bindings[3]{};
    for (uint32_t i = 0; i < 3; ++i)
        bindings[i] = {i, i < 2 ? VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                       VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = 3;
    info.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &info, nullptr, &l.setLayout));
    const VkDescriptorSetLayout sets[2] = {sceneSet, l.setLayout};
    const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(LensPush)};
    VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout.setLayoutCount = 2;
    layout.pSetLayouts = sets;
    layout.pushConstantRangeCount = 1;
    layout.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &layout, nullptr, &l.layout));
    createLensSet(ctx, l);
    l.sampler = createTextureSampler(ctx, TextureFilter::Nearest);
    slots = std::max(slots, 1u);
    l.stats = createBuffer(ctx, kCountsSize * slots, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           true);
    l.recorded.assign(slots, false);
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical, &families, nullptr);
    std::vector<VkQueueFamilyProperties> props(families);
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical, &families, props.data());
    l.timed = ctx.queueFamily < families && props[ctx.queueFamily].timestampValidBits > 0 &&
              ctx.properties.limits.timestampPeriod > 0.0f;
    if (l.timed) {
        VkQueryPoolCreateInfo q{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        q.queryType = VK_QUERY_TYPE_TIMESTAMP;
        q.queryCount = kQueriesPerSlot * slots;
        VK_CHECK(vkCreateQueryPool(ctx.device, &q, nullptr, &l.timestamps));
    }
}

void destroyLens(Context& ctx, Lens& l) {
    destroyImage(ctx, l.frameColour);
    destroyImage(ctx, l.frameDepth);
    destroyImage(ctx, l.exactColour);
    destroyBuffer(ctx, l.stats);
    if (l.timestamps) vkDestroyQueryPool(ctx.device, l.timestamps, nullptr);
    if (l.sampler) vkDestroySampler(ctx.device, l.sampler, nullptr);
    if (l.pool) vkDestroyDescriptorPool(ctx.device, l.pool, nullptr);
    if (l.layout) vkDestroyPipelineLayout(ctx.device, l.layout, nullptr);
    if (l.setLayout) vkDestroyDescriptorSetLayout(ctx.device, l.setLayout, nullptr);
    l = Lens{};
}

LensShaders buildLensShaders(Context& ctx, const Lens& l, VkPipelineLayout sceneLayout, VkFormat colourFormat,
                             VkPipelineCache cache, const std::vector<uint32_t>& vertex,
                             const std::vector<uint32_t>& exact, const std::vector<uint32_t>& lens,
                             bool pipelinesNow) {
    LensShaders s;
    s.sceneLayout = sceneLayout;
    s.colourFormat = colourFormat;
    try {
        s.vertex = createShaderModule(ctx, vertex);
        s.exact = createShaderModule(ctx, exact);
        s.lens = createShaderModule(ctx, lens);
        if (pipelinesNow) {
            prepareLensPipeline(ctx, l, s, cache);
            exactPipelineFor(ctx, s, cache, 0);
        }
    } catch (...) {
        destroyLensShaders(ctx, s);
        throw;
    }
    return s;
}

void destroyLensShaders(Context& ctx, LensShaders& s) {
    for (auto& [shape, p] : s.exactPipelines) vkDestroyPipeline(ctx.device, p, nullptr);
    if (s.lensPipeline) vkDestroyPipeline(ctx.device, s.lensPipeline, nullptr);
    for (VkShaderModule m : {s.vertex, s.exact, s.lens})
        if (m) vkDestroyShaderModule(ctx.device, m, nullptr);
    s = LensShaders{};
}

void prepareLensPipeline(Context& ctx, const Lens& l, LensShaders& s, VkPipelineCache cache) {
    if (s.lensPipeline) return;
    s.lensPipeline = createGraphicsPipeline(ctx, l.layout, fullScreen(s.vertex, s.lens, s.colourFormat, cache));
    ++s.builds;
}

VkPipeline exactPipelineFor(Context& ctx, LensShaders& s, VkPipelineCache cache, int shape) {
    auto it = s.exactPipelines.find(shape);
    if (it != s.exactPipelines.end()) return it->second;
    // The exact image is always RGBA8: the lens pass reads it, whatever the target's format.
    PipelineDesc d = fullScreen(s.vertex, s.exact, VK_FORMAT_R8G8B8A8_UNORM, cache);
    // blocks.glsl's constants at their defaults (0..13 read the uniforms, 14 and 15 are 0), and
    // exact.frag's shape at 16.
    d.specialization.assign(14, -1);
    d.specialization.insert(d.specialization.end(), {0, 0, shape});
    const VkPipeline p = createGraphicsPipeline(ctx, s.sceneLayout, d);
    ++s.builds;
    return s.exactPipelines[shape] = p;
}

void prepareLens(Context& ctx, Lens& l, uint32_t width, uint32_t height, VkFormat frameFormat) {
    const VkExtent2D extent{std::max(width, 1u), std::max(height, 1u)};
    if (l.frameColour.image && l.frameColour.extent.width == extent.width &&
        l.frameColour.extent.height == extent.height && l.frameFormat == frameFormat)
        return;
    // The frames in flight use the old images; none exist after releaseIdleLens.
    if (l.frameColour.image) VK_CHECK(vkDeviceWaitIdle(ctx.device));
    destroyImage(ctx, l.frameColour);
    destroyImage(ctx, l.frameDepth);
    destroyImage(ctx, l.exactColour);
    const VkImageUsageFlags colour = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    l.frameColour = createImage(ctx, extent, frameFormat, colour, VK_IMAGE_ASPECT_COLOR_BIT);
    l.frameDepth = createImage(ctx, extent, kDepthFormat, depthUsage(ctx),
                               VK_IMAGE_ASPECT_DEPTH_BIT);
    l.exactColour = createImage(ctx, extent, VK_FORMAT_R8G8B8A8_UNORM, colour, VK_IMAGE_ASPECT_COLOR_BIT);
    l.frameFormat = frameFormat;
    writeSet(ctx, l);
}

bool releaseIdleLens(Context& ctx, Lens& l, uint64_t frame, uint32_t framesInFlight) {
    // As lastDrawn + idle < frame: the counter starts again at 0 after a shader reload (the
    // device idle then), and a larger lastDrawn must not wrap round.
    if (!l.frameColour.image || l.lastDrawn + std::max<uint64_t>(kLensIdleFrames, framesInFlight) >= frame)
        return false;
    destroyImage(ctx, l.frameColour);
    destroyImage(ctx, l.frameDepth);
    destroyImage(ctx, l.exactColour);
    return true;
}

Lens createWarmLens(Context& ctx, const Lens& l, uint32_t width, uint32_t height, VkFormat frameFormat) {
    Lens w;
    w.setLayout = l.setLayout;
    w.layout = l.layout;
    w.sampler = l.sampler;
    try {
        createLensSet(ctx, w);
        w.stats = createBuffer(ctx, kCountsSize, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               true);
        w.recorded.assign(1, false);
        prepareLens(ctx, w, width, height, frameFormat);  // no images yet: no wait
    } catch (...) {
        destroyWarmLens(ctx, w);
        throw;
    }
    return w;
}

void destroyWarmLens(Context& ctx, Lens& warm) {
    warm.setLayout = VK_NULL_HANDLE;  // l's
    warm.layout = VK_NULL_HANDLE;
    warm.sampler = VK_NULL_HANDLE;
    destroyLens(ctx, warm);
}

RenderTarget lensFrameTarget(const Lens& l) {
    return {l.frameColour.image, l.frameColour.view, l.frameColour.format,
            l.frameDepth.image,  l.frameDepth.view,  l.frameDepth.format, l.frameColour.extent};
}

void recordLensBegin(VkCommandBuffer cmd, Lens& l, uint32_t slot) {
    // The host read this slot's counts before (its frame is done); the lens pass adds to them.
    // The fill's stage is CLEAR in synchronization2, COPY to the validation layer of Debian 12:
    // both are named, as for the transparency lists.
    memoryBarrier(cmd, {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
                  {VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    vkCmdFillBuffer(cmd, l.stats.buffer, kCountsSize * slot, kCountsSize, 0);
    memoryBarrier(cmd,
                  {VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                  {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
    if (l.timed) {
        vkCmdResetQueryPool(cmd, l.timestamps, kQueriesPerSlot * slot, kQueriesPerSlot);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, l.timestamps, kQueriesPerSlot * slot);
    }
    l.recorded.at(slot) = true;
}

LensPass lensPassOf(const State& s, VkPipeline exactPipeline, int shape) {
    LensPass pass;
    pass.output = s.lens == LensError ? LensOutput::Error : LensOutput::Exact;
    pass.exactPipeline = exactPipeline;
    pass.push = exactPushOf(s);
    pass.exactArea = exactAreaOf(shape, s);
    pass.background = s.background;
    return pass;
}

void recordLensEnd(VkCommandBuffer cmd, Lens& l, const LensShaders& shaders, const LensPass& pass,
                   VkDescriptorSet sceneSet, const RenderTarget& target, uint32_t slot) {
    if (l.timed)
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, l.timestamps, kQueriesPerSlot * slot + 1);
    toShaderRead(cmd, l.frameColour);

    // The exact surface; alpha 0 where no ray hits.
    toAttachment(cmd, l.exactColour.image);
    beginColourOnly(cmd, l.exactColour.view, l.exactColour.extent, VK_ATTACHMENT_LOAD_OP_CLEAR,
                    glm::vec4(glm::vec3(pass.background), 0.0f));
    vkCmdSetScissor(cmd, 0, 1, &pass.exactArea);  // the clear covers the rest
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.exactPipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, shaders.sceneLayout, 0, 1, &sceneSet, 0, nullptr);
    vkCmdPushConstants(cmd, shaders.sceneLayout,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof pass.push, &pass.push);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
    if (l.timed)
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, l.timestamps, kQueriesPerSlot * slot + 2);
    toShaderRead(cmd, l.exactColour);

    // What the lens shows, into the target.
    toAttachment(cmd, target.colour);
    beginColourOnly(cmd, target.colourView, target.extent, VK_ATTACHMENT_LOAD_OP_DONT_CARE, glm::vec4(0.0f));
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, shaders.lensPipeline);
    const VkDescriptorSet sets[2] = {sceneSet, l.set};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, l.layout, 0, 2, sets, 0, nullptr);
    const LensPush lp{pass.background, int32_t(pass.output), slot};
    vkCmdPushConstants(cmd, l.layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof lp, &lp);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
    memoryBarrier(cmd, {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
                  {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT});
}

std::optional<LensStats> readLensStats(Context& ctx, const Lens& l, uint32_t slot) {
    if (slot >= l.recorded.size() || !l.recorded[slot]) return std::nullopt;
    const auto* counts = reinterpret_cast<const uint32_t*>(static_cast<const uint8_t*>(l.stats.mapped) + kCountsSize * slot);
    const uint32_t* channel = counts;
    const uint32_t* worst = counts + 256;
    LensStats st;
    double squares = 0.0;
    for (int v = 0; v < 256; ++v) {
        st.pixels += worst[v];
        squares += double(channel[v]) * v * v;
        if (worst[v]) st.maxError = v;
    }
    st.rmse = st.pixels ? std::sqrt(squares / (3.0 * double(st.pixels))) : 0.0;
    if (l.timed) {
        uint64_t t[kQueriesPerSlot]{};
        const VkResult r = vkGetQueryPoolResults(ctx.device, l.timestamps, kQueriesPerSlot * slot, kQueriesPerSlot,
                                                 sizeof t, t, sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
        if (r == VK_SUCCESS) {
            const double ms = ctx.properties.limits.timestampPeriod * 1e-6;
            st.frameMs = double(t[1] - t[0]) * ms;
            st.exactMs = double(t[2] - t[1]) * ms;
        } else if (r != VK_NOT_READY) {
            VK_CHECK(r);
        }
    }
    return st;
}

}  // namespace tp3
