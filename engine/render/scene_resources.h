// What the scene draws from, made once or on first use: the textures (loaded, mipmapped and
// uploaded the first time a frame asks), the samplers, the models' meshes (bounded:
// render/mesh_cache.h), the axes and the light marker, and the frame slots (uniforms and the
// descriptor set each frame in flight writes).
#pragma once
#include <cstdint>
#include "render/renderer.h"

namespace tp3 {

// The white texture and samplers, count frame slots, the axes and the marker's meshes.
void createSceneResources(Renderer& r, uint32_t slotCount);
// Everything createSceneResources and the frames made (the device idle).
void destroySceneResources(Renderer& r);
// Loads, mipmaps and uploads texture texnumero now unless it already is; throws TextureError
// for an unusable file, and then nothing changes. Once uploaded, a texture is kept: its file
// is not read again.
void prepareTexture(Renderer& r, int texnumero);
// The texture of texnumero (the white one for none), loaded on first use (prepareTexture).
const Image& textureFor(Renderer& r, int texnumero);
// keep: one of warmUp's meshes, never released. The others are (render/mesh_cache.h), once no
// frame in flight can draw them: the plan's mesh pointer is recorded before the next prepareFrame.
// corners: the filled wireframe draws it, so its corners are made if they are not yet.
const GpuMesh& modelMesh(Renderer& r, const State& s, bool keep = false, bool corners = false);
// The slot's binding 4, rewritten only when the view or sampler changes.
void bindTexture(Renderer& r, FrameSlot& slot, VkImageView view, VkSampler sampler);
void writeUniforms(Renderer& r, const FrameSlot& slot, const UniformBlocks& u);

}  // namespace tp3
