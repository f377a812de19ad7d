// POV-Ray transforms as column-vector matrices, and their application to triangle sets.
//
// POV-Ray documents a left-handed rule: point the left thumb along the positive axis, the fingers curl in the
// positive direction. With x right, y up and z into the screen, looking down from +y a positive turn about y is
// clockwise, so +x goes to -z. Numerically that is the standard rotation matrix R_y(t) = [c 0 s; 0 1 0; -s 0 c],
// and likewise for x and z: handedness changes how the axes are drawn, not the numbers.
#include "lang/shapes.h"

#include <cmath>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

namespace thrifty::lang {

glm::mat4 translate_matrix(glm::vec3 offset) { return glm::translate(glm::mat4(1.0f), offset); }

glm::mat4 rotate_matrix(glm::vec3 degrees) {
  const glm::mat4 identity(1.0f);
  const glm::mat4 rx = glm::rotate(identity, glm::radians(degrees.x), glm::vec3(1, 0, 0));
  const glm::mat4 ry = glm::rotate(identity, glm::radians(degrees.y), glm::vec3(0, 1, 0));
  const glm::mat4 rz = glm::rotate(identity, glm::radians(degrees.z), glm::vec3(0, 0, 1));
  return rz * ry * rx;  // x first, then y, then z
}

glm::mat4 scale_matrix(glm::vec3 factors) { return glm::scale(glm::mat4(1.0f), factors); }

std::optional<std::string> check_transform(const glm::mat4& world_from_object) {
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < 4; ++row) {
      if (!std::isfinite(world_from_object[column][row])) return "transform has a non-finite entry";
    }
  }
  if (glm::determinant(glm::mat3(world_from_object)) == 0.0f) {
    return "transform is singular (it flattens the shape, e.g. a scale of 0)";
  }
  return std::nullopt;
}

void transform(TriangleSet& set, const glm::mat4& world_from_object) {
  for (glm::vec3& p : set.positions) p = glm::vec3(world_from_object * glm::vec4(p, 1.0f));
  // A mirror turns counter-clockwise into clockwise: swap two corners so the front stays the front.
  if (glm::determinant(glm::mat3(world_from_object)) < 0.0f) {
    for (std::size_t t = 0; t + 2 < set.indices.size(); t += 3) std::swap(set.indices[t + 1], set.indices[t + 2]);
  }
}

}  // namespace thrifty::lang
