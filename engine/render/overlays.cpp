#include "render/overlays.h"
#include <cmath>
#include "gpu/pipelines.h"
#include "gpu/shaders.h"
#include "gpu/targets.h"

namespace tp3 {

std::vector<ColouredVertex> makeAxes(float length) {
    const glm::vec3 o(0), r(1, 0, 0), g(0, 1, 0), b(0, 0, 1);
    return {{o, r}, {length * r, r}, {o, g}, {length * g, g}, {o, b}, {length * b, b}};
}

std::vector<ColouredVertex> makeMarkerSphere(float radius, glm::vec3 colour) {
    const int slices = 12, stacks = 8;
    auto point = [&](int i, int j) {
        const float lon = 2.0f * float(M_PI) * float(i) / float(slices);
        const float lat = float(M_PI) * (float(j) / float(stacks) - 0.5f);
        return ColouredVertex{radius * glm::vec3(std::cos(lat) * std::cos(lon),
                                                 std::sin(lat), std::cos(lat) * std::sin(lon)),
                              colour};
    };
    std::vector<ColouredVertex> v;
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            ColouredVertex a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1),
                           d = point(i, j + 1);
            v.insert(v.end(), {a, b, c, a, c, d});
        }
    return v;
}

OverlayPipelines buildOverlays(Context& ctx, VkPipelineLayout layout, VkFormat colourFormat,
                               const std::vector<uint32_t>& vertex, const std::vector<uint32_t>& fragment) {
    OverlayPipelines o;
    try {
        o.vertex = createShaderModule(ctx, vertex);
        o.fragment = createShaderModule(ctx, fragment);
        PipelineDesc d;
        d.vertex = o.vertex;
        d.fragment = o.fragment;
        d.vertexLayout = VertexLayout::Coloured;
        d.colourFormat = colourFormat;
        d.depthFormat = kDepthFormat;
        d.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
        o.lines = createGraphicsPipeline(ctx, layout, d);
        d.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        o.triangles = createGraphicsPipeline(ctx, layout, d);
    } catch (...) {
        destroyOverlays(ctx, o);
        throw;
    }
    return o;
}

void destroyOverlays(Context& ctx, OverlayPipelines& o) {
    for (VkPipeline p : {o.lines, o.triangles})
        if (p) vkDestroyPipeline(ctx.device, p, nullptr);
    for (VkShaderModule s : {o.vertex, o.fragment})
        if (s) vkDestroyShaderModule(ctx.device, s, nullptr);
    o = OverlayPipelines{};
}

}  // namespace tp3
