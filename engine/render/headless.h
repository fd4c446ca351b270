// The renderer drawing into memory: no window, no GLFW.
#pragma once
#include <cstdint>
#include <vector>
#include "gpu/context.h"
#include "gpu/frame_commands.h"
#include "gpu/targets.h"
#include "render/renderer.h"
#include "scene/state.h"

namespace tp3 {

struct Headless {
    Context ctx;
    Renderer renderer;
    OffscreenTarget target;
    FrameCommands commands;  // recorded again every frame
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
};

struct FrameRGBA8 {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // row 0 is the top row
};
struct FrameRGBA32F {
    int width = 0, height = 0;
    std::vector<float> rgba;
};

// format: VK_FORMAT_R8G8B8A8_UNORM or VK_FORMAT_R32G32B32A32_SFLOAT.
void createHeadless(Headless& h, const ContextOptions& options,
                    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM, const RendererOptions& renderer = {});
void destroyHeadless(Headless& h);
// Renders one frame of s (the target follows s.width x s.height) and reads it back.
FrameRGBA8 renderFrame(Headless& h, const State& s);
// The same into out, whose storage is reused from frame to frame.
void renderFrameInto(Headless& h, const State& s, FrameRGBA8& out);
// Renders without reading back (any colour format): for warming pipelines.
void drawFrame(Headless& h, const State& s);
FrameRGBA32F renderFrameFloat(Headless& h, const State& s);

}  // namespace tp3
