#include "render/scene_resources.h"
#include <algorithm>
#include <cstring>
#include <optional>
#include <tuple>
#include "gpu/descriptors.h"
#include "gpu/textures.h"
#include "io/texture_io.h"
#include "render/overlays.h"
#include "scene/shapes.h"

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

// The model's mesh as the renderer makes it (the test seam's triangle order included).
Mesh modelMeshData(const Renderer& r, const State& s, int tex) {
    Mesh mesh = makeModelMesh(s.model, s.tessellation, tex);
    if (r.options.reverseTriangles)
        for (size_t i = 0, j = mesh.indices.size() - 3; i < j; i += 3, j -= 3)
            std::swap_ranges(mesh.indices.begin() + i, mesh.indices.begin() + i + 3, mesh.indices.begin() + j);
    return mesh;
}

}  // namespace

void createSceneResources(Renderer& r, uint32_t slotCount) {
    Context& ctx = *r.ctx;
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
}

void destroySceneResources(Renderer& r) {
    Context& ctx = *r.ctx;
    for (auto& [key, mesh] : r.meshes) destroyMesh(ctx, mesh);
    destroyRetiredMeshes(ctx, r.meshUse);
    destroyMesh(ctx, r.axes);
    destroyMesh(ctx, r.markerSphere);
    destroyMesh(ctx, r.markerLine);
    for (auto& slot : r.slots) destroyBuffer(ctx, slot.uniforms);
    for (VkSampler sampler : {r.whiteSampler, r.sampler, r.anisotropicSampler})
        if (sampler) vkDestroySampler(ctx.device, sampler, nullptr);
    destroyImage(ctx, r.whiteTexture);
    for (auto& [n, texture] : r.textures) destroyImage(ctx, texture);
}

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

void prepareTexture(Renderer& r, int texnumero) { (void)textureFor(r, texnumero); }

void bindTexture(Renderer& r, FrameSlot& slot, VkImageView view, VkSampler sampler) {
    if (slot.boundView == view && slot.boundSampler == sampler) return;
    writeDescriptors(*r.ctx, slot.set, {imageItem(BindingTexture, view, sampler)});
    slot.boundView = view;
    slot.boundSampler = sampler;
}

void writeUniforms(Renderer& r, const FrameSlot& slot, const UniformBlocks& u) {
    auto* base = static_cast<uint8_t*>(slot.uniforms.mapped);
    std::memcpy(base + r.blockOffsets[0], &u.lightSource, sizeof u.lightSource);
    std::memcpy(base + r.blockOffsets[1], &u.frontMaterial, sizeof u.frontMaterial);
    std::memcpy(base + r.blockOffsets[2], &u.lightModel, sizeof u.lightModel);
    std::memcpy(base + r.blockOffsets[3], &u.varsUnif, sizeof u.varsUnif);
}

const GpuMesh& modelMesh(Renderer& r, const State& s, bool keep, bool corners) {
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
    useMesh(*r.ctx, r.meshes, r.meshUse, key, r.modelPipelines.frame, r.modelPipelines.settings.framesInFlight, keep, made);
    return m;
}

}  // namespace tp3
