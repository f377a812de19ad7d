#pragma once
/// Form-factor estimate and bounds of a link receiver <- sender (docs/solver.md S2). Thread-safe (reads only).
#include "solver/solver_state.h"

namespace thrifty::solver {

/// The geometric part of a link; visibility is estimated separately.
struct LinkEstimate {
  float F = 0.0f;      ///< unoccluded point-to-sender form factor, averaged over the receiver
  float Fmin = 0.0f;   ///< lower and upper estimate of the point-to-sender form factor over the receiver
  float Fmax = 0.0f;
};

/// Estimates the link r <- s. Surface-surface: the analytic point-to-triangle form factor at seven receiver points
/// (corners, edge midpoints, centroid, the receiver split in four where they spread), F their degree-3
/// quadrature and Fmin / Fmax their range widened by 10%; facing parallel triangles a small gap apart: the covered
/// share.
/// A cluster at either end: the isotropic cluster formula and the sphere + normal-cone bound. Fmax == 0 means
/// no energy can flow (the link is dropped). A self-link has F = 0, Fmin = 0, Fmax = 1 (it must be refined).
LinkEstimate estimate_link(const SolverState& state, NodeId r, NodeId s);

}  // namespace thrifty::solver
