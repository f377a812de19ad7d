#pragma once
/// Form-factor estimate and bounds of a link receiver <- sender (docs/solver.md S2). Thread-safe (reads only).
#include "solver/solver_state.h"

namespace thrifty::solver {

/// The geometric part of a link; visibility is estimated separately.
struct LinkEstimate {
  float F = 0.0f;      ///< unoccluded point-to-sender form factor, averaged over the receiver
  float Fmin = 0.0f;   ///< lower and upper estimate of the point-to-sender form factor over the receiver
  float Fmax = 0.0f;
  bool sender_back = false;  ///< a double-sided surface sender is seen from its back: it sends B - Be
};

/// Estimates the link r <- s. Surface-surface: the analytic point-to-triangle form factor at seven receiver points
/// (corners, edge midpoints, centroid), F their degree-3 quadrature and Fmin / Fmax their range widened by 10%.
/// A cluster at either end: the isotropic cluster formula and the sphere + normal-cone bound. Fmax == 0 means
/// no energy can flow (the link is dropped). A self-link has F = 0, Fmin = 0, Fmax = 1 (it must be refined).
LinkEstimate estimate_link(const SolverState& state, NodeId r, NodeId s);

/// The receiver's normal used towards a point: flipped towards `toward` when the node is double-sided.
glm::vec3 facing_normal(const Node& node, glm::vec3 toward);

}  // namespace thrifty::solver
