#pragma once
/// The pinhole camera of a render: rays through continuous pixel positions and the projection of world points
/// back onto the image. Left-handed like POV-Ray: forward = normalize(look_at - location),
/// right = normalize(cross(up, forward)), true up = cross(forward, right); pixel row 0 is the top. A mirrored
/// camera (scene::Camera::mirrored) has right = -normalize(cross(up, forward)).
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lang/scene/scene.h"

namespace thrifty::gather {

/// A primary ray: world-space origin and unit direction.
struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;
};

class Camera {
 public:
  /// Frames the scene camera for a `width` x `height` image; fov is the vertical field of view, aspect
  /// width / height. A degenerate camera (look_at == location, up parallel to the view) gets a fallback frame.
  Camera(const scene::Camera& camera, int width, int height);

  /// The ray through continuous pixel position (px, py): (0, 0) is the top-left image corner, (width, height)
  /// the bottom-right, a pixel's centre is (x + 0.5, y + 0.5). Thread-safe.
  Ray ray(glm::vec2 pixel_position) const;

  /// The continuous pixel position of world point `p` and its depth along `forward()` (scene units), or nothing
  /// if p lies closer than `near` in front of the eye. Thread-safe.
  std::optional<glm::vec3> project(glm::vec3 p, float near = 1e-6f) const;

  /// The eye and the unit frame vectors, world space.
  glm::vec3 location() const { return location_; }
  glm::vec3 forward() const { return forward_; }
  glm::vec3 right() const { return right_; }
  glm::vec3 up() const { return up_; }

 private:
  glm::vec3 location_, forward_, right_, up_;
  float tan_half_fov_ = 1.0f;  ///< tan(fov / 2), vertical
  float aspect_ = 1.0f;        ///< width / height
  int width_ = 1, height_ = 1;
};

}  // namespace thrifty::gather
