#pragma once
/// Geometry shared by the push, the vertex pass and the point shader: the unoccluded irradiance a sender node
/// gives a receiving point (analytic for triangle senders, isotropic for clusters; docs/solver.md S1, S4), the
/// radiosity a sender shows towards a point, and receiver and sender sizes for the penumbra (eq. 5).
/// All functions read the solution only and are thread-safe.
#include <glm/vec3.hpp>

#include "solver/solution.h"

namespace thrifty::gather {

/// Analytic point-to-triangle form factor of surface sender `s` at x with normal n, unoccluded. (Every surface is
/// one-sided: a double-sided one is two input triangles, docs/solver.md "Double-sided surfaces".)
float triangle_form_factor(const solver::Node& s, glm::vec3 x, glm::vec3 n);

/// Isotropic cluster form factor A_c cos+(th_x) / (4 pi d^2) at x, clamped to 1; the distance is kept at least
/// the cluster's bounding radius.
float cluster_form_factor(const solver::Node& c, glm::vec3 x, glm::vec3 n);

/// Unoccluded form factor of any sender node at x: the triangle or the cluster formula above.
float sender_form_factor(const solver::Node& s, glm::vec3 x, glm::vec3 n);

/// Unoccluded form factor of sender node `s` of `solution` at x, as its radiosity B_s sees it: analytic for a
/// triangle; for a cluster, the isotropic formula while x lies at least kClusterOpenRatio bounding radii from the
/// centroid and the bounding sphere clears x's tangent plane, else the cluster is opened and its parts summed,
/// weighted by their luminance:
/// Y(B_s) F = sum_parts Y(B_part F_part) (so a light inside a cluster counts where it is, not at the centroid).
/// Such an F may exceed 1 (a light brighter than the cluster's mean B); B_s F stays the irradiance.
float sender_form_factor(const solver::Solution& solution, solver::NodeId s, glm::vec3 x, glm::vec3 n);

/// Distance from a cluster's centroid, in bounding radii, below which sender_form_factor opens the cluster.
inline constexpr float kClusterOpenRatio = 2.0f;

/// True if cluster `c` is opened at x (normal n): x lies within kClusterOpenRatio bounding radii of its centroid,
/// or its bounding sphere reaches x's tangent plane.
bool cluster_opens_at(const solver::Node& c, glm::vec3 x, glm::vec3 n);

/// Unoccluded irradiance (W/m^2 RGB) of node `s` at x: sum of B F over its parts, clusters opened where
/// cluster_opens_at (at most a few hundred nodes; beyond that the isotropic formula stands).
glm::vec3 opened_irradiance(const solver::Solution& solution, solver::NodeId s, glm::vec3 x, glm::vec3 n);

/// The same sum with each part priced 1 instead of B: the share of x's view that `s` fills, unoccluded, lights
/// included (as solver::ClosureShares::filled counts them).
float opened_view(const solver::Solution& solution, solver::NodeId s, glm::vec3 x, glm::vec3 n);

/// The largest diameter of a sender (paper eq. 5: D_s): longest edge of a triangle, box diagonal of a cluster.
float sender_diameter(const solver::Node& s);

}  // namespace thrifty::gather
