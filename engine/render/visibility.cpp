#include "render/visibility.h"
#include <algorithm>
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

}  // namespace tp3
