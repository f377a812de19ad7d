#pragma once
/// Form factors shared by the solver and the final gather (docs/solver.md S4).
#include <glm/vec3.hpp>

namespace thrifty::solver {

/// Analytic form factor from a differential area at `x` (normal `n_x`) to the triangle (p0, p1, p2) whose front
/// faces along normalize(cross(p1 - p0, p2 - p0)). The triangle is clipped to x's tangent plane first; returns 0
/// if x lies behind the triangle. Unoccluded; dimensionless.
float point_to_triangle_form_factor(glm::vec3 x, glm::vec3 n_x, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2);

/// Differential point-to-point kernel G = cos+(theta_x) cos+(theta_y) / (pi r^2); multiply by an area for a
/// form factor.
float point_to_point_kernel(glm::vec3 x, glm::vec3 n_x, glm::vec3 y, glm::vec3 n_y);

}  // namespace thrifty::solver
