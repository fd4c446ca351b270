#include "render/layers.h"
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include "gpu/check.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/rendering.h"
#include "gpu/shaders.h"

namespace tp3 {
namespace {

constexpr VkDeviceSize kHeader = 32;  // count, capacity, width, merged, mergedRows, pad (layers.glsl LayerNodes)
constexpr VkDeviceSize kNodeSize = 16;
// The lists hold partly transparent fragments only (texel edges), usually a few per cent of
// the pixels; a state whose material alpha is below 1 makes every fragment partial.
constexpr uint32_t kMinCapacity = 1 << 16;
constexpr VkDeviceSize kMaxNodesBytes = VkDeviceSize(512) << 20;
// The tiles buffer (shaders/layers.glsl LayerTiles): the indirect draw and the grid, then per
// tile its mark, then the tiles listed, then tile 0 for a first draw.
constexpr uint32_t kTile = 16;  // layers.glsl kLayerTile
constexpr VkDeviceSize kTilesHeader = 32;
constexpr uint32_t kSetBindings = 5;  // heads, nodes, tiles, node depths, opaque depth

uint32_t tileCount(const Layers& l) { return l.tilesX * l.tilesY; }

// Where the lists' buffers are read in a frame: the partial layer and the resolve's fragments,
// the resolve's vertices and its indirect draw (the tiles).
constexpr Sync kListsUsed{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                              VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                              VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT};

// No tile marked (the partial layer marks and lists them again): before each band's partial
// layer, with the draw's vertex count set to 0. Writes disjoint from the header's.
void clearTileMarks(VkCommandBuffer cmd, const Layers& l) {
    vkCmdFillBuffer(cmd, l.tiles.buffer, kTilesHeader, VkDeviceSize(tileCount(l)) * sizeof(uint32_t), 0);
}

// The part of area within the target and rows [rowsTop, rowsBottom) (may be empty).
VkRect2D areaWithin(const VkRect2D& area, VkExtent2D extent, uint32_t rowsTop, uint32_t rowsBottom) {
    const uint32_t x = std::min(uint32_t(std::max(area.offset.x, 0)), extent.width);
    const uint32_t y = std::min(uint32_t(std::max(area.offset.y, 0)), extent.height);
    const uint32_t top = std::max(y, rowsTop);
    const uint64_t end = std::min({uint64_t(y) + area.extent.height, uint64_t(extent.height), uint64_t(rowsBottom)});
    const uint32_t bottom = uint32_t(std::max<uint64_t>(end, top));
    return {{int32_t(x), int32_t(top)}, {std::min(area.extent.width, extent.width - x), bottom - top}};
}

void writeSet(Context& ctx, const Layers& l) {
    writeDescriptors(ctx, l.set,
                     {bufferItem(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, l.heads.buffer),
                      bufferItem(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, l.nodes.buffer),
                      bufferItem(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, l.tiles.buffer),
                      bufferItem(3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, l.nodeDepths.buffer),
                      bufferItem(4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, l.opaqueDepth.buffer)});
}

}  // namespace

void createLayers(Context& ctx, Layers& l, uint32_t slots) {
    // The resolve's vertex stage reads the tiles (and declares the rest: layers.glsl).
    VkDescriptorSetLayoutBinding bindings[kSetBindings]{};
    for (uint32_t i = 0; i < kSetBindings; ++i)
        bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = kSetBindings;
    info.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &info, nullptr, &l.setLayout));
    l.supported = ctx.features.fragmentStoresAndAtomics;
    if (!l.supported) return;
    l.depthCopy = depthCopyable(ctx);
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kSetBindings};
    VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool.maxSets = 1;
    pool.poolSizeCount = 1;
    pool.pPoolSizes = &size;
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &pool, nullptr, &l.pool));
    VkDescriptorSetAllocateInfo a{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    a.descriptorPool = l.pool;
    a.descriptorSetCount = 1;
    a.pSetLayouts = &l.setLayout;
    VK_CHECK(vkAllocateDescriptorSets(ctx.device, &a, &l.set));
    l.asked = createBuffer(ctx, VkDeviceSize(std::max(slots, 1u)) * kMaxLayerBands * sizeof(uint32_t),
                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    std::memset(l.asked.mapped, 0, l.asked.size);  // no slot has asked for anything yet
}

void destroyLayers(Context& ctx, Layers& l) {
    destroyBuffer(ctx, l.heads);
    destroyBuffer(ctx, l.nodes);
    destroyBuffer(ctx, l.nodeDepths);
    destroyBuffer(ctx, l.opaqueDepth);
    destroyBuffer(ctx, l.tiles);
    destroyBuffer(ctx, l.asked);
    if (l.pool) vkDestroyDescriptorPool(ctx.device, l.pool, nullptr);
    if (l.setLayout) vkDestroyDescriptorSetLayout(ctx.device, l.setLayout, nullptr);
    l = Layers{};
}

LayersResolve buildLayersResolve(Context& ctx, const Layers& l, VkPipelineLayout layout, VkFormat colourFormat,
                                 const std::vector<uint32_t>& vertex, const std::vector<uint32_t>& fragment) {
    LayersResolve r;
    r.layout = layout;
    if (!l.supported) return r;
    try {
        r.vertex = createShaderModule(ctx, vertex);
        r.fragment = createShaderModule(ctx, fragment);
        PipelineDesc d;
        d.vertex = r.vertex;
        d.fragment = r.fragment;
        d.vertexLayout = VertexLayout::None;
        d.blend = Blend::Premultiplied;
        d.depthTest = d.depthWrite = false;
        d.colourFormat = colourFormat;
        d.depthFormat = VK_FORMAT_UNDEFINED;  // the resolve's rendering has no depth
        r.pipeline = createGraphicsPipeline(ctx, layout, d);
    } catch (...) {
        destroyLayersResolve(ctx, r);
        throw;
    }
    return r;
}

void destroyLayersResolve(Context& ctx, LayersResolve& r) {
    if (r.pipeline) vkDestroyPipeline(ctx.device, r.pipeline, nullptr);
    for (VkShaderModule m : {r.vertex, r.fragment})
        if (m) vkDestroyShaderModule(ctx.device, m, nullptr);
    r = LayersResolve{};
}

bool layersFit(const Context& ctx, const Layers& l, uint32_t width, uint32_t height) {
    return l.supported && VkDeviceSize(width) * height * sizeof(uint32_t) <= ctx.properties.limits.maxStorageBufferRange;
}

void prepareLayers(Context& ctx, Layers& l, uint32_t width, uint32_t height, uint32_t maxNodesAllowed) {
    const uint32_t pixels = width * height;
    const VkDeviceSize maxBytes = std::min<VkDeviceSize>(kMaxNodesBytes, ctx.properties.limits.maxStorageBufferRange);
    VkDeviceSize maxNodes = (maxBytes - kHeader) / kNodeSize;
    if (maxNodesAllowed) maxNodes = std::min<VkDeviceSize>(maxNodes, maxNodesAllowed);
    l.maxNodes = uint32_t(maxNodes);
    uint32_t capacity = uint32_t(std::min<VkDeviceSize>(std::max({l.capacity, kMinCapacity, pixels}), maxNodes));
    if (l.wanted > capacity) capacity = uint32_t(std::min<VkDeviceSize>(VkDeviceSize(l.wanted) * 5 / 4, maxNodes));
    if (width != l.width || height != l.height || l.bands.size() < 2) {
        // As many bands as before, of equal heights: a window resized at 4K keeps fitting.
        const uint32_t n = std::clamp<uint32_t>(uint32_t(l.bands.size()) - (l.bands.empty() ? 0 : 1), 1, std::max(height, 1u));
        l.bands.resize(n + 1);
        for (uint32_t i = 0; i <= n; ++i) l.bands[i] = uint32_t(uint64_t(height) * i / n);
    }
    if (l.heads.buffer && width == l.width && height == l.height && capacity == l.capacity) return;
    VK_CHECK(vkDeviceWaitIdle(ctx.device));  // the frames in flight use the old buffers
    if (width != l.width || height != l.height || !l.heads.buffer) {
        destroyBuffer(ctx, l.heads);
        l.heads = createBuffer(ctx, VkDeviceSize(std::max(pixels, 1u)) * sizeof(uint32_t),
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
        destroyBuffer(ctx, l.opaqueDepth);
        l.opaqueDepth = createBuffer(ctx, VkDeviceSize(std::max(pixels, 1u)) * sizeof(float),
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
        destroyBuffer(ctx, l.tiles);
        l.tilesX = (width + kTile - 1) / kTile;
        l.tilesY = (height + kTile - 1) / kTile;
        l.tiles = createBuffer(ctx, kTilesHeader + (2 * VkDeviceSize(l.tilesX) * l.tilesY + 1) * sizeof(uint32_t),
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                   VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                               false);
    }
    if (capacity != l.capacity || !l.nodes.buffer) {
        destroyBuffer(ctx, l.nodes);
        l.nodes = createBuffer(ctx, kHeader + VkDeviceSize(capacity) * kNodeSize,
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                   VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                               false);
        destroyBuffer(ctx, l.nodeDepths);
        l.nodeDepths = createBuffer(ctx, VkDeviceSize(capacity) * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
    }
    l.width = width;
    l.height = height;
    l.capacity = capacity;
    writeSet(ctx, l);
}

bool layersOverflowed(Layers& l, uint32_t slot) {
    if (!l.asked.mapped || l.bands.size() < 2) return false;
    const uint32_t* counts = static_cast<const uint32_t*>(l.asked.mapped) + size_t(slot) * kMaxLayerBands;
    const uint32_t n = uint32_t(l.bands.size() - 1);
    bool over = false, merge = false;
    for (uint32_t b = 0; b < n; ++b) {
        over = over || counts[b] > l.capacity;
        // Two neighbours that would fill half the buffer together: one band is enough there.
        merge = merge || (b + 1 < n && uint64_t(counts[b]) + counts[b + 1] <= l.capacity / 2);
    }
    if (!over && !merge) return false;  // the usual case: nothing allocated
    std::vector<uint32_t> next{0};
    bool redraw = false;
    if (!over) {
        uint64_t sum = 0;
        for (uint32_t b = 0; b < n; ++b) {
            if (b > 0 && sum + counts[b] > l.capacity / 2) {
                next.push_back(l.bands[b]);
                sum = 0;
            }
            sum += counts[b];
        }
    } else {
        for (uint32_t b = 0; b < n; ++b) {
            const uint32_t c = counts[b], top = l.bands[b], rows = l.bands[b + 1] - top;
            if (c > l.capacity) l.wanted = std::max(l.wanted, std::min(c, l.maxNodes));
            if (c > l.capacity && l.capacity < l.maxNodes) redraw = true;  // the buffer grows (to hold it)
            // More than a buffer holds: equal parts sized for the whole buffer with a margin (a
            // part that still overflows is cut again on the next try).
            const uint64_t wantedParts = c > l.maxNodes ? (uint64_t(c) * 5 / 4 + l.maxNodes - 1) / l.maxNodes : 1;
            const uint64_t room = kMaxLayerBands - (next.size() - 1) - (n - b - 1);  // bands still allowed
            const uint32_t parts = uint32_t(std::min<uint64_t>({wantedParts, rows, room}));
            if (c > l.maxNodes && parts == 1 && !l.warnedFull) {  // a single row, or no band left
                std::fprintf(stderr,
                             "tp3: warning: %u partly transparent fragments in rows %u-%u, room for %u: only "
                             "the first %u shaded are kept, so the frame may differ from run to run\n",
                             c, top, top + rows - 1, l.maxNodes, l.maxNodes);
                l.warnedFull = true;
            }
            if (parts > 1) redraw = true;
            for (uint32_t i = 1; i < parts; ++i) next.push_back(top + uint32_t(uint64_t(rows) * i / parts));
            next.push_back(top + rows);
        }
        next.pop_back();
    }
    next.push_back(l.height);
    l.bands = std::move(next);
    return redraw;
}

VkRect2D layersBandRect(const Layers& l, uint32_t band) {
    return {{0, int32_t(l.bands.at(band))}, {l.width, l.bands.at(band + 1) - l.bands.at(band)}};
}

void recordLayersClear(VkCommandBuffer cmd, const Layers& l, const LayersPass& pass) {
    // The previous frame's resolve and count copy read these buffers.
    memoryBarrier(cmd,
                  {kListsUsed.stages | VK_PIPELINE_STAGE_2_COPY_BIT, kListsUsed.access | VK_ACCESS_2_TRANSFER_READ_BIT},
                  {VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    vkCmdFillBuffer(cmd, l.heads.buffer, 0, VK_WHOLE_SIZE, 0);  // no link: every list empty
    const uint32_t mergedRows = pass.merged ? l.bands.at(1) : 0;  // the first band's
    const std::array<uint32_t, 8> header{0, l.capacity, l.width, pass.merged ? 1u : 0u, mergedRows, 0, 0, 0};
    vkCmdUpdateBuffer(cmd, l.nodes.buffer, 0, sizeof header, header.data());
    // The indirect draw (no vertex yet, one instance) and the grid; no tile marked; tile 0
    // after the list.
    const std::array<uint32_t, 8> tiles{0, 1, 0, 0, l.tilesX, l.tilesY, l.width, l.height};
    vkCmdUpdateBuffer(cmd, l.tiles.buffer, 0, sizeof tiles, tiles.data());
    clearTileMarks(cmd, l);
    vkCmdFillBuffer(cmd, l.tiles.buffer, kTilesHeader + 2 * VkDeviceSize(tileCount(l)) * sizeof(uint32_t),
                    sizeof(uint32_t), 0);
    memoryBarrier(cmd, {VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                  kListsUsed);
}

void recordLayersNextBand(VkCommandBuffer cmd, const Layers& l) {
    // The previous band's resolve and count copy read the nodes; its colour and the first
    // rendering's depth are loaded by the next band's rendering. Only frames cut into bands
    // come here, so one broad barrier.
    memoryBarrier(
        cmd,
        {kListsUsed.stages | VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT |
             VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
         kListsUsed.access | VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
             VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT},
        {VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT |
             VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
             VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
         VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
             VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
             VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
    // The heads need no clearing: a band's fragments (its scissor) touch its own pixels only.
    vkCmdFillBuffer(cmd, l.nodes.buffer, 0, sizeof(uint32_t), 0);  // count
    // The tiles do: a tile across the bands' edge is listed again by the next band.
    vkCmdFillBuffer(cmd, l.tiles.buffer, 0, sizeof(uint32_t), 0);  // the draw's vertices
    clearTileMarks(cmd, l);
    // A fill is CLEAR in synchronization2, COPY to Debian 12's synchronization validation.
    memoryBarrier(cmd, {VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                  kListsUsed);
}

void recordOpaqueDepthCopy(VkCommandBuffer cmd, const Layers& l, const LayersPass& pass, const RenderTarget& target) {
    const VkPipelineStageFlags2 tests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    transitionImage(cmd, target.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, {tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT},
                    {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    // Rows as the heads (pixelIndex): the copy's rows are the target's width apart.
    const VkRect2D r = areaWithin(pass.area, target.extent, 0, target.extent.height);
    if (r.extent.width > 0 && r.extent.height > 0) {
        VkBufferImageCopy region{};
        region.bufferOffset = (VkDeviceSize(r.offset.y) * l.width + uint32_t(r.offset.x)) * sizeof(float);
        region.bufferRowLength = l.width;
        region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
        region.imageOffset = {r.offset.x, r.offset.y, 0};
        region.imageExtent = {r.extent.width, r.extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, target.depth, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, l.opaqueDepth.buffer, 1,
                               &region);
    }
    // Back for the bands after the first, which load it; the next frame's transition from
    // UNDEFINED waits for the depth tests, and so, through this barrier, for the copy.
    transitionImage(cmd, target.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, {VK_PIPELINE_STAGE_2_COPY_BIT, 0},
                    {tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
    memoryBarrier(cmd, {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                  {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT});
}

void recordLayersResolve(VkCommandBuffer cmd, const Layers& l, const LayersResolve& resolve, const LayersPass& pass,
                         const RenderTarget& target, uint32_t slot, uint32_t band) {
    // The lists are complete; the colour target's writes come before the blend reads them.
    memoryBarrier(cmd,
                  {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                  {kListsUsed.stages | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT |
                       VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                       VK_ACCESS_2_TRANSFER_READ_BIT});
    beginRendering(cmd, {{0, 0}, target.extent},
                   colourAttachment(target.colourView, VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_STORE));
    const VkViewport viewport{0, 0, float(target.extent.width), float(target.extent.height), 0.0f, 1.0f};
    // The listed tiles' triangles, cut to the area and the band: llvmpipe then bins and shades
    // only the pixels of tiles that hold a list.
    const VkRect2D rows = layersBandRect(l, band);
    const VkRect2D scissor = areaWithin(pass.area, target.extent, rows.offset.y, rows.offset.y + rows.extent.height);
    if (scissor.extent.width > 0 && scissor.extent.height > 0) {  // else the band has no list
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, resolve.pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, resolve.layout, 1, 1, &l.set, 0, nullptr);
        if (pass.firstDraw)
            vkCmdDraw(cmd, 6, 1, 6 * tileCount(l), 0);  // the tile after the list: tile 0
        else
            vkCmdDrawIndirect(cmd, l.tiles.buffer, 0, 1, sizeof(VkDrawIndirectCommand));
    }
    vkCmdEndRendering(cmd);
    const VkBufferCopy count{0, (VkDeviceSize(slot) * kMaxLayerBands + band) * sizeof(uint32_t), sizeof(uint32_t)};
    vkCmdCopyBuffer(cmd, l.nodes.buffer, l.asked.buffer, 1, &count);
    hostReadBarrier(cmd, l.asked.buffer);
}

}  // namespace tp3
