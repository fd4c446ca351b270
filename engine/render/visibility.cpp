#include "render/visibility.h"
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tp3 {

ViewOfBounds viewOf(const MeshBounds& bounds, const glm::mat4& modelView, float nearPlane) {
    const glm::mat3 linear(modelView);
    // The Frobenius norm bounds how much the matrix can stretch a radius, whatever it is.
    const float stretch = std::sqrt(glm::dot(linear[0], linear[0]) + glm::dot(linear[1], linear[1]) +
                                    glm::dot(linear[2], linear[2]));
    const glm::vec3 centre = glm::vec3(modelView * glm::vec4(bounds.centre, 1.0f));
    const float radius = bounds.radius * stretch;
    const glm::vec3 a = glm::abs(centre);
    ViewOfBounds v;
    const float extent = std::max({a.x, a.y, a.z}) + radius;
    v.eyeExtent = std::isfinite(extent) ? extent : std::numeric_limits<float>::max();
    // Eye space looks down -z: the whole sphere beyond the near plane is z + r < -near.
    v.backFacesHidden = bounds.closed && glm::determinant(linear) > 0.0f && std::isfinite(radius) &&
                        centre.z + radius < -nearPlane;
    return v;
}

VkRect2D screenRectOf(const MeshBounds& bounds, const glm::mat4& modelView, const glm::mat4& projection,
                      float nearPlane, VkExtent2D extent) {
    const VkRect2D whole{{0, 0}, extent};
    // The box of the vertices in eye space, a parallelepiped: the drawn part of the model lies in
    // its part beyond the near plane, whose corners are the box's corners there and the points
    // where its edges cross the plane.
    glm::vec3 eye[8];
    for (int c = 0; c < 8; ++c) {
        eye[c] = glm::vec3(modelView * glm::vec4((c & 1) ? bounds.hi.x : bounds.lo.x, (c & 2) ? bounds.hi.y : bounds.lo.y,
                                                 (c & 4) ? bounds.hi.z : bounds.lo.z, 1.0f));
        if (!std::isfinite(eye[c].x) || !std::isfinite(eye[c].y) || !std::isfinite(eye[c].z)) return whole;
    }
    std::array<glm::vec3, 8 + 12> points;  // the corners and the 12 edges' crossings, at most
    size_t count = 0;
    for (int c = 0; c < 8; ++c) {
        if (eye[c].z <= -nearPlane) points[count++] = eye[c];
        for (int axis = 1; axis < 8; axis <<= 1) {  // the edge to the corner across one axis
            const int d = c | axis;
            if (d == c) continue;
            const float za = eye[c].z + nearPlane, zb = eye[d].z + nearPlane;
            if ((za < 0.0f) != (zb < 0.0f)) points[count++] = eye[c] + (eye[d] - eye[c]) * (za / (za - zb));
        }
    }
    if (count == 0) return whole;  // nothing beyond the near plane
    float x0 = std::numeric_limits<float>::max(), y0 = x0, x1 = -x0, y1 = -x0;
    for (size_t i = 0; i < count; ++i) {
        const glm::vec4 clip = projection * glm::vec4(points[i], 1.0f);
        if (!(clip.w > 0.0f)) return whole;
        const float x = (clip.x / clip.w + 1.0f) * 0.5f * float(extent.width);
        const float y = (1.0f - clip.y / clip.w) * 0.5f * float(extent.height);  // y = +1 at the top row
        if (!std::isfinite(x) || !std::isfinite(y)) return whole;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
    }
    // A pixel of margin each side: the rounding of the projection here and in the rasterizer.
    auto clampTo = [](float v, uint32_t size) { return uint32_t(std::clamp(v, 0.0f, float(size))); };
    const uint32_t left = clampTo(std::floor(x0) - 1.0f, extent.width), right = clampTo(std::ceil(x1) + 1.0f, extent.width);
    const uint32_t top = clampTo(std::floor(y0) - 1.0f, extent.height), bottom = clampTo(std::ceil(y1) + 1.0f, extent.height);
    return {{int32_t(left), int32_t(top)}, {right - left, bottom - top}};
}

}  // namespace tp3
