#include "gather/screen/camera.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace thrifty::gather {
namespace {

glm::vec3 safe_normalize(glm::vec3 v, glm::vec3 fallback) {
  float length = glm::length(v);
  return length > 1e-20f && std::isfinite(length) ? v / length : fallback;
}

}  // namespace

Camera::Camera(const scene::Camera& camera, int width, int height)
    : location_(camera.location), width_(width > 0 ? width : 1), height_(height > 0 ? height : 1) {
  forward_ = safe_normalize(camera.look_at - camera.location, glm::vec3(0.0f, 0.0f, 1.0f));
  right_ = safe_normalize(glm::cross(camera.up, forward_), glm::vec3(0.0f));
  if (right_ == glm::vec3(0.0f)) {
    // up parallel to the view: pick any up that is not.
    glm::vec3 other = std::abs(forward_.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    right_ = glm::normalize(glm::cross(other, forward_));
  }
  up_ = glm::cross(forward_, right_);
  if (camera.mirrored) right_ = -right_;  // POV-Ray's mirrored image: the same view, left and right swapped
  double fov = camera.fov > 0.0 && camera.fov < 180.0 ? camera.fov : 45.0;
  tan_half_fov_ = static_cast<float>(std::tan(0.5 * fov * glm::pi<double>() / 180.0));
  aspect_ = static_cast<float>(width_) / static_cast<float>(height_);
}

Ray Camera::ray(glm::vec2 pixel_position) const {
  float sx = (2.0f * pixel_position.x / static_cast<float>(width_) - 1.0f) * tan_half_fov_ * aspect_;
  float sy = (1.0f - 2.0f * pixel_position.y / static_cast<float>(height_)) * tan_half_fov_;
  return {location_, glm::normalize(forward_ + sx * right_ + sy * up_)};
}

std::optional<glm::vec3> Camera::project(glm::vec3 p, float near) const {
  glm::vec3 d = p - location_;
  float z = glm::dot(d, forward_);
  if (!(z > near)) return std::nullopt;
  float sx = glm::dot(d, right_) / z / (tan_half_fov_ * aspect_);
  float sy = glm::dot(d, up_) / z / tan_half_fov_;
  return glm::vec3(0.5f * (sx + 1.0f) * static_cast<float>(width_), 0.5f * (1.0f - sy) * static_cast<float>(height_), z);
}

}  // namespace thrifty::gather
