#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

namespace neatfx::render {

std::optional<CameraPose> parse_camera_pose(const std::string& text) {
    float yaw = 0, pitch = 0, dist = 0;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%f,%f,%f%c", &yaw, &pitch, &dist, &extra) != 3) return std::nullopt;
    if (!std::isfinite(yaw) || !std::isfinite(pitch) || !(dist > 0.0f) || dist > kMaxPoseDistance) return std::nullopt;
    return CameraPose{yaw, pitch, dist};
}

std::string camera_pose_error(std::string_view field, const std::string& text) {
    return std::string(field) + " \"" + text + "\": expected yaw,pitch,dist (dist > 0)";
}

glm::vec3 OrbitCamera::eye() const {
    const float yaw = glm::radians(yaw_deg);
    const float pitch = glm::radians(std::clamp(pitch_deg, -89.0f, 89.0f));
    const float d = std::max(distance, 1e-3f);
    return target + d * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                  std::cos(pitch) * std::cos(yaw));
}

glm::mat4 OrbitCamera::view() const {
    return glm::lookAt(eye(), target, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 OrbitCamera::projection(float aspect) const {
    const float fov = glm::radians(std::clamp(fov_deg, 1.0f, 170.0f));
    const float n = std::max(near_plane, 1e-4f);
    return glm::perspective(fov, aspect > 0.0f ? aspect : 1.0f, n, std::max(far_plane, n * 2.0f));
}

}  // namespace neatfx::render
