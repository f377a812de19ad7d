#pragma once
/// Links pushed down to the leaf-mesh triangles (paper 2.2; docs/gather.md G1): every link into a triangle's HR
/// leaf or any ancestor (clusters included) becomes a compact leaf link with F recomputed at the triangle
/// (analytic at the centroid for triangle senders, isotropic for clusters, opened near the triangle; see
/// sender_form_factor) and visibility reused.
/// Built per triangle, on the fly; thread-safe (reads the solution only).
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "solver/solution.h"

namespace thrifty::gather {

/// One pushed link, triangle t <- sender s (24 bytes).
struct LeafLink {
  solver::NodeId sender = solver::kNoNode;
  float F = 0.0f;          ///< unoccluded form factor at t's centroid
  float F_spread = 0.0f;   ///< Fmax - Fmin over t (link oracle, eq. 3); 0 unless asked for
  float V = 1.0f;          ///< visibility reused from the HR link
  float V_factor = 0.0f;   ///< eq. 4: partial ? min(1, h_t / P_ts) : 0, with P from eq. 5; 0 unless asked for
  bool shaft = false;      ///< something may block s inside t (shaft_occupied); filled only if asked for
};

/// The receiving side of a leaf-mesh triangle.
struct LeafReceiver {
  glm::vec3 corner[3];
  glm::vec3 centroid;
  glm::vec3 normal;            ///< front normal of its HR leaf
  float longest_edge = 0.0f;   ///< h_t of eq. 4
};

/// The receiver of leaf-mesh triangle `t`.
LeafReceiver leaf_receiver(const solver::Solution& solution, std::uint32_t t);

/// What the push's shaft tests read besides the solution, made once per push (docs/gather.md, "Shadows between the
/// vertices", cost): per node, the smallest altitude of the triangles the walk can reach below it, so that a
/// subtree with no blocker narrow enough to count is skipped whole. It changes no answer.
struct ShaftIndex {
  std::vector<float> min_altitude;
  /// The fields of a cluster node that the walk reads, copied close together (a solver::Node is 168 bytes, and the
  /// walk reads three of its cache lines; these are 52 bytes), by node id. Only the walk's memory traffic changes.
  struct WalkNode {
    glm::vec3 box_lo{0.0f}, box_hi{0.0f}, centroid{0.0f};
    float radius = 0.0f;
    std::uint32_t first = 0;   ///< first child, or (no children) first member in cluster_members
    std::uint32_t count = 0;   ///< children, or members
    std::uint8_t cluster = 0;  ///< 1 for a cluster
    std::uint8_t members = 0;  ///< 1 for a cluster without children: `first`, `count` index its members
  };
  std::vector<WalkNode> nodes;
};

ShaftIndex make_shaft_index(const solver::Solution& solution);

/// Pushes every link into t's element and its ancestors down to t, sorted by sender id. Links with F = 0 or with
/// a black sender are dropped. With `with_bounds`, F_spread and V_factor are filled too (the link oracle's
/// needs: six more analytic form factors per link, the centroid's being F; none for a link with V = 0).
/// With `with_shafts`, `shaft` is filled (shaft_occupied): the visibility may swing inside t although the HR's
/// rays and t's corners all agree; `index` and `hints` (one hint per sender id, kept by the caller's thread) only
/// make the tests faster.
std::vector<LeafLink> push_links_to_leaf(const solver::Solution& solution, std::uint32_t t, bool with_bounds,
                                         bool with_shafts = false, const ShaftIndex* index = nullptr,
                                         std::vector<solver::NodeId>* hints = nullptr);

/// Conservative test (docs/gather.md, "Shadows between the vertices"): true if some input triangle other than
/// the sender's own may cut a segment from a point of receiver r to a point of sender s, i.e. its bounding sphere
/// meets the convex hull of r's and s's bounding spheres and it is not wholly behind r's plane (nor behind a
/// surface sender's plane). False means V(x, s) is the same at every point x of r. With `narrow_only`, only
/// blockers whose shadow may be narrower than r's longest edge count (altitude + eq. 5 penumbra): a wider shadow
/// covers one of r's corners, where the vertex values see it. Walks the cluster hierarchy, skipping the subtrees
/// that can hold no such blocker; `index` (make_shaft_index of this solution) lets it skip more, and `hint`, a
/// blocker found for a neighbouring receiver, is tried first and set to the blocker found. Neither changes the
/// answer (docs/performance.md, "Slow spots left", 4).
bool shaft_occupied(const solver::Solution& solution, solver::NodeId s, const LeafReceiver& r,
                    bool narrow_only = true, const ShaftIndex* index = nullptr, solver::NodeId* hint = nullptr);

/// shaft_occupied for the cone from the point x (normal n) to s, every blocker counted: false means nothing can
/// block any segment from x to s. `hint` as for shaft_occupied (a blocker found for a nearby point) and `index`
/// (make_shaft_index of this solution) change no answer, only the work.
bool point_shaft_occupied(const solver::Solution& solution, solver::NodeId s, glm::vec3 x, glm::vec3 n,
                          solver::NodeId* hint = nullptr, const ShaftIndex* index = nullptr);

/// The pushed links of a set of triangles (a chunk of the mesh, so the whole scene's leaf links never exist at
/// once; docs/gather.md G1).
struct LeafLinkTable {
  std::vector<std::uint32_t> triangles;       ///< sorted, unique
  std::vector<std::vector<LeafLink>> links;   ///< links[i] belong to triangles[i]

  /// The links of triangle t; empty if t is not in the table.
  std::span<const LeafLink> of(std::uint32_t t) const;
  std::size_t link_count() const;
};

/// Pushes the links of every triangle in `triangles` (sorted, unique), in parallel (TBB). Deterministic. With
/// `with_shafts`, each link's flag is push_links_to_leaf's; the shafts of the triangles under one HR node are
/// tested together first, which changes only the work (docs/gather.md, "Shadows between the vertices", cost).
/// `extras`, if not empty, holds per entry of `triangles` whether that triangle gets the bounds and shafts asked
/// for (a triangle that no vertex pass reads needs neither); a triangle without them has F_spread, V_factor 0 and
/// `shaft` false, and every other triangle's links are the same as without `extras`.
LeafLinkTable push_links_to_leaves(const solver::Solution& solution, std::vector<std::uint32_t> triangles,
                                   bool with_bounds, bool with_shafts = false,
                                   std::span<const std::uint8_t> extras = {});

/// Paper eq. 5: the penumbra width that sender s casts through blocker point `blocker` on a receiver at
/// `receiver_centre` with normal `receiver_normal`: D_s (cos a_s / cos a_r) (d_br / d_sb), cos a_r >= 0.1.
float penumbra_width(const solver::Node& s, glm::vec3 blocker, glm::vec3 receiver_centre, glm::vec3 receiver_normal);

}  // namespace thrifty::gather
