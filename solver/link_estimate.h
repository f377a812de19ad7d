#pragma once
/// Form-factor estimate and bounds of a link receiver <- sender (docs/solver.md S2). Thread-safe (reads only).
#include "solver/solver_state.h"

namespace thrifty::solver {

/// The geometric part of a link; visibility is estimated separately.
struct LinkEstimate {
  float F = 0.0f;      ///< unoccluded point-to-sender form factor, averaged over the receiver
  float Fmin = 0.0f;   ///< lower and upper estimate of the point-to-sender form factor over the receiver
  float Fmax = 0.0f;
  bool cut = false;    ///< the SplitTest passed before the quadrature ended: F is not estimated, the link splits
};

/// The oracle's test for splitting a surface-surface link before tracing (docs/solver.md S3): the link splits
/// once power * (Fmax - Fmin) > threshold.
struct SplitTest {
  double power = 0.0;      ///< the oracle's power per unit form factor
  double threshold = 0.0;
};

/// Estimates the link r <- s. Surface-surface: the analytic point-to-triangle form factor at seven receiver points
/// (corners, edge midpoints, centroid, the receiver split in four where they spread), F their degree-3
/// quadrature and Fmin / Fmax their range widened by 10%; facing parallel triangles a small gap apart: the covered
/// share.
/// A cluster at either end: the isotropic cluster formula and the sphere + normal-cone bound. Fmax == 0 means
/// no energy can flow (the link is dropped). A self-link has F = 0, Fmin = 0, Fmax = 1 (it must be refined).
/// With `split`, the quadrature of a surface-surface link stops as soon as the points seen so far pass the test
/// (the other points could only widen the range); F is then not estimated and `cut` is set. Fmin and Fmax are
/// those of the points seen, which pass the test as the full estimate's would.
LinkEstimate estimate_link(const SolverState& state, NodeId r, NodeId s, const SplitTest* split = nullptr);

}  // namespace thrifty::solver
