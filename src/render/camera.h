// The orbit camera: it circles a target point (the system) at a yaw, pitch and distance, with
// a vertical field of view. World space is y-up, right-handed, in the effect's units. Also the
// text of an explicit pose ("yaw,pitch,dist"), read the same by the CLI and the editor.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

namespace neatfx::render {

/// The vertical field of view, degrees, of every view that does not set its own: the CLI's
/// renders, the exports, the editor's cells, zoom view and thumbnails, the clip splat.
inline constexpr float kDefaultFovDeg = 45.0f;

/// An explicit orbit pose (the CLI's --camera yaw,pitch,dist), aimed at the effect's view centre.
struct CameraPose {
    float yaw_deg = 30.0f;    ///< degrees
    float pitch_deg = 20.0f;  ///< degrees
    float distance = 10.0f;   ///< units
};

/// The farthest pose distance a typed pose may ask for, units.
inline constexpr float kMaxPoseDistance = 1e5f;

/// "yaw,pitch,dist": degrees, degrees, units (finite, 0 < dist <= kMaxPoseDistance), nothing
/// after; else nullopt. What `neatfx render --camera` and the editor's Evolve toward take.
std::optional<CameraPose> parse_camera_pose(const std::string& text);
/// What a pose text parse_camera_pose refuses is told, `field` naming where it was typed
/// ("--camera" on the command line, "camera" in the editor).
std::string camera_pose_error(std::string_view field, const std::string& text);

struct OrbitCamera {
    float yaw_deg = 30.0f;    ///< degrees around +y, 0 = looking from +z towards -z
    float pitch_deg = 20.0f;  ///< degrees above the xz plane, clamped to +-89
    float distance = 10.0f;   ///< units from the target, > 0
    float fov_deg = kDefaultFovDeg;  ///< vertical field of view, degrees, 1..170
    glm::vec3 target{0.0f};   ///< the point looked at, world units
    float near_plane = 0.05f;  ///< units
    float far_plane = 1000.0f;  ///< units

    /// The camera position, world units.
    glm::vec3 eye() const;
    /// World -> view matrix (glm::lookAt from eye() to target, +y up).
    glm::mat4 view() const;
    /// View -> clip matrix for an aspect ratio width / height.
    glm::mat4 projection(float aspect) const;
};

}  // namespace neatfx::render
