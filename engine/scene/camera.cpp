#include "scene/camera.h"
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include "scene/shapes.h"

namespace tp3 {

glm::mat4 rotationMatrix(const State& s) {
    glm::mat4 m(1.0f);
    m = glm::rotate(m, glm::radians(s.phi), glm::vec3(-1, 0, 0));
    m = glm::rotate(m, glm::radians(s.theta), glm::vec3(0, 1, 0));
    return m;
}

FrameMatrices computeMatrices(const State& s) {
    FrameMatrices f;
    f.model = glm::scale(rotationMatrix(s), glm::vec3(s.modelScale)) * modelPlacement(s.model);
    f.view = glm::lookAt(glm::vec3(0, 0, s.cameraDistance), glm::vec3(0), glm::vec3(0, 1, 0));
    const float aspect = float(s.width) / float(s.height);
    if (s.perspective) {
        f.projection = glm::perspectiveRH_ZO(glm::radians(s.fovy), aspect, s.nearPlane, s.farPlane);
    } else {
        const float h = s.orthoHalfHeight;
        f.projection = glm::orthoRH_ZO(-h * aspect, h * aspect, -h, h, s.nearPlane, s.farPlane);
    }
    f.normal = glm::inverseTranspose(glm::mat3(f.view * f.model));
    return f;
}

glm::vec2 textureOffset(const State& s) {
    if (!s.textureSliding) return glm::vec2(0.0f);
    // In double, and wrapped: the frame count grows without bound, a float offset would not.
    const double seconds = double(s.frame) / 60.0;
    const double u = double(s.textureScroll.x) * seconds, v = double(s.textureScroll.y) * seconds;
    return glm::vec2(float(u - std::floor(u)), float(v - std::floor(v)));
}

}  // namespace tp3
