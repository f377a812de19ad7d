#pragma once
/// Shadow-ray visibility of a link receiver <- sender (docs/solver.md S2). Stratified points on both ends, seeded
/// by a hash of (seed, receiver, sender), so the result never depends on thread scheduling. Thread-safe.
#include <cstdint>

#include "solver/solver_state.h"

namespace thrifty::solver {

/// Most shadow rays per link; RadiositySettings::shadow_rays is clamped to [1, kMaxShadowRays].
inline constexpr int kMaxShadowRays = 64;

struct VisibilityEstimate {
  float V = 0.0f;           ///< unblocked / facing sample pairs (0 if no pair faces each other)
  bool partial = false;     ///< 0 < unblocked < facing
  std::uint32_t rays = 0;   ///< shadow rays traced
  /// Bit i: facing pair i is blocked, for the first kKnownPairs pairs (the later passes over the final links
  /// read it instead of tracing the same pairs again).
  std::uint16_t blocked = 0;
};

/// The facing pairs whose blocked bits a link keeps (VisibilityEstimate::blocked): all of them at the default 16
/// shadow rays; a link with more traces them again where they are needed.
inline constexpr int kKnownPairs = 16;

/// Casts the link's shadow rays. A sample pair counts only if each point lies in front of the other's surface
/// (either side for a double-sided surface); pairs that do not face each other carry no light and are not traced.
/// For a cluster end the points lie on its input triangles, chosen by area. With `stop_when_partial`, a link
/// found partial by a first few pairs returns at once, its V not estimated (for a link the oracle splits if it is
/// partial, docs/solver.md "Rays only where they decide"); otherwise the result is the same with or without it.
VisibilityEstimate estimate_visibility(const SolverState& state, NodeId r, NodeId s, bool stop_when_partial = false);

/// Fills state.member_samples from the cluster members and the tracer's epsilon (after the hierarchy is built).
void prepare_member_samples(SolverState& state);

/// An unblocked sample pair's sender end: where it lies, on which input triangle, and the pair's kernel weight.
struct SenderPoint {
  glm::vec3 p{0.0f};
  std::uint32_t triangle = 0;
  float weight = 0.0f;
};

/// The link's sample pairs (the same ones as estimate_visibility), traced again if `trace` (else all count as
/// open) unless `blocked` (estimate_visibility's bits) covers them all: writes the sender ends of the unblocked
/// ones to `out` (room for kMaxShadowRays); `traced` gets the rays cast. Returns their number.
int open_sender_points(const SolverState& state, NodeId r, NodeId s, bool trace, SenderPoint* out,
                       std::uint32_t& traced, const std::uint16_t* blocked = nullptr);

struct BlockerEstimate {
  bool valid = false;
  glm::vec3 point{0.0f};    ///< world space: the blocking hit nearest the receiver over all blocked rays
  std::uint32_t rays = 0;
};

/// Re-traces the link's sample pairs (the same ones as estimate_visibility) for the blocker nearest the receiver;
/// with `blocked` (estimate_visibility's bits) only those it marks blocked, where it covers them all.
BlockerEstimate nearest_blocker(const SolverState& state, NodeId r, NodeId s, const std::uint16_t* blocked = nullptr);

}  // namespace thrifty::solver
