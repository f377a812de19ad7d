#pragma once
/// A linear RGB image in memory: radiance per pixel (or any per-pixel figure), row 0 at the top.
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace thrifty::gather {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> pixels;  ///< width * height, row-major, row 0 at the top

  Image() = default;
  Image(int w, int h, glm::vec3 fill = glm::vec3(0.0f))
      : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
  glm::vec3& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const glm::vec3& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

}  // namespace thrifty::gather
