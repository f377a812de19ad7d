// Tessellation of the language's analytic shapes into outward-facing triangles (front = cross(b - a, c - a)).
// Parameters are checked up front; every result is also checked triangle by triangle, so a shape never hands
// on a triangle without a normal (e.g. a tiny radius far from the origin that rounds to nothing in float).
#include "lang/shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace thrifty::lang {
namespace {

constexpr int kMaxSphereSubdivisions = 8;
constexpr int kMinSegments = 3;
constexpr int kMaxSegments = 4096;
/// A triangle whose area is below this fraction of its longest edge squared counts as zero-area.
constexpr double kMinRelativeArea = 1e-8;
/// Polygon vertices may lie off the polygon's best-fit plane by this fraction of its bounding-box diagonal.
/// Measured data is not exactly flat: the Cornell box's red wall is twisted by 3.2 mm, so its corners lie
/// 0.8 mm (1.02e-3 of its 784 mm diagonal) off the best-fit plane.
constexpr double kPlanarTolerance = 2e-3;
/// A polygon turning back by less than this sine at a vertex still counts as convex (collinear points).
constexpr double kConvexTolerance = 1e-4;

using Vec = glm::dvec3;

std::string number(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

ShapeResult failure(std::string message) {
  ShapeResult result;
  result.error = std::move(message);
  return result;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// Appends a triangle of existing vertex indices.
void add(TriangleSet& set, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  set.indices.insert(set.indices.end(), {a, b, c});
}

std::uint32_t add_vertex(TriangleSet& set, Vec p) {
  set.positions.emplace_back(p);
  return static_cast<std::uint32_t>(set.positions.size() - 1);
}

/// The final guard: a generated shape whose triangles lost their area in float is refused, not passed on.
ShapeResult checked(TriangleSet set, const char* shape) {
  if (first_degenerate_triangle(set)) {
    return failure(std::string(shape) + " is too small for its position: its triangles lose their area in " +
                   "single precision");
  }
  ShapeResult result;
  result.triangles = std::move(set);
  return result;
}

std::optional<std::string> check_segments(const char* shape, int segments) {
  if (segments >= kMinSegments && segments <= kMaxSegments) return std::nullopt;
  return std::string(shape) + " segments must be between " + std::to_string(kMinSegments) + " and " +
         std::to_string(kMaxSegments) + ", got " + std::to_string(segments);
}

/// Two unit vectors u, v with (u, v, axis) right-handed: cross(u, v) = axis.
std::pair<Vec, Vec> basis(Vec axis) {
  const Vec helper = std::abs(axis.x) < 0.9 ? Vec(1, 0, 0) : Vec(0, 1, 0);
  const Vec u = glm::normalize(glm::cross(helper, axis));
  return {u, glm::cross(axis, u)};
}

/// A ring of `segments` points around `center` in the plane spanned by u, v, counter-clockwise about
/// cross(u, v); a radius of 0 gives one point (an apex).
std::vector<std::uint32_t> add_ring(TriangleSet& set, Vec center, Vec u, Vec v, double radius, int segments) {
  if (radius == 0.0) return std::vector<std::uint32_t>(segments, add_vertex(set, center));
  std::vector<std::uint32_t> ring;
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / segments;
    ring.push_back(add_vertex(set, center + radius * (std::cos(angle) * u + std::sin(angle) * v)));
  }
  return ring;
}

/// A fan from a new centre vertex over `ring`; faces along cross(u, v) unless `reverse`.
void add_cap(TriangleSet& set, Vec center, const std::vector<std::uint32_t>& ring, bool reverse) {
  const std::uint32_t c = add_vertex(set, center);
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (reverse)
      add(set, c, ring[(k + 1) % n], ring[k]);
    else
      add(set, c, ring[k], ring[(k + 1) % n]);
  }
}

/// The side of a frustum between two rings, facing away from the axis; skips the half of each quad that an
/// apex (a ring of one repeated point) collapses.
void add_side(TriangleSet& set, const std::vector<std::uint32_t>& bottom, const std::vector<std::uint32_t>& top) {
  const std::size_t n = bottom.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    if (bottom[k] != bottom[next]) add(set, bottom[k], bottom[next], top[next]);
    if (top[k] != top[next]) add(set, bottom[k], top[next], top[k]);
  }
}

}  // namespace

bool is_degenerate_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 single = glm::cross(b - a, c - a);
  const float single_length2 = glm::dot(single, single);
  // A normal computed in float, as the solver will, must be finite: its squared length may not underflow.
  if (!std::isfinite(single_length2) || single_length2 < std::numeric_limits<float>::min()) return true;
  const Vec e1 = Vec(b) - Vec(a), e2 = Vec(c) - Vec(a), e3 = Vec(c) - Vec(b);
  const double longest2 = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
  return glm::length(glm::cross(e1, e2)) <= kMinRelativeArea * longest2;
}

std::optional<std::size_t> first_degenerate_triangle(const TriangleSet& set) {
  for (std::size_t t = 0; t + 2 < set.indices.size(); t += 3) {
    const auto& p = set.positions;
    if (is_degenerate_triangle(p[set.indices[t]], p[set.indices[t + 1]], p[set.indices[t + 2]])) return t / 3;
  }
  return std::nullopt;
}

ShapeResult make_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  if (!finite(a) || !finite(b) || !finite(c)) return failure("triangle has a non-finite corner");
  if (is_degenerate_triangle(a, b, c)) return failure("triangle is degenerate (zero area)");
  ShapeResult result;
  result.triangles.positions = {a, b, c};
  result.triangles.indices = {0, 1, 2};
  return result;
}

namespace {

/// A polygon corner and its 1-based number in the input, for messages.
struct Corner {
  Vec p;
  int number;
};

/// The corners without repeated consecutive points or a repeated closing point.
std::vector<Corner> distinct_corners(const std::vector<glm::vec3>& points) {
  std::vector<Corner> corners;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (corners.empty() || Vec(points[i]) != corners.back().p) corners.push_back({Vec(points[i]), int(i) + 1});
  }
  while (corners.size() > 1 && corners.back().p == corners.front().p) corners.pop_back();
  return corners;
}

/// Newell's area vector (twice the area, along the normal of the winding), leaving out corner `skip`.
Vec area_vector(const std::vector<Corner>& corners, std::size_t skip = std::size_t(-1)) {
  std::vector<Vec> ring;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (i != skip) ring.push_back(corners[i].p);
  }
  Vec sum(0.0);
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) sum += glm::cross(ring[i] - ring[0], ring[i + 1] - ring[0]);
  return sum;
}

struct Plane {
  Vec point;
  Vec normal;  ///< unit
  double distance(Vec p) const { return std::abs(glm::dot(p - point, normal)); }
};

/// The plane through the centroid of the corners (except `skip`) along their area vector.
std::optional<Plane> fit_plane(const std::vector<Corner>& corners, std::size_t skip = std::size_t(-1)) {
  const Vec area = area_vector(corners, skip);
  if (glm::dot(area, area) == 0.0) return std::nullopt;
  Vec centroid(0.0);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (i != skip) centroid += corners[i].p;
  }
  const double count = double(corners.size() - (skip < corners.size() ? 1 : 0));
  return Plane{centroid / count, glm::normalize(area)};
}

/// The corner that stands out from the plane of the others: the one whose removal leaves the flattest rest,
/// ties going to the one lying farthest off; returns its message.
std::string non_planar_message(const std::vector<Corner>& corners, double tolerance) {
  std::size_t best = 0;
  double best_rest = HUGE_VAL, best_off = -1.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const std::optional<Plane> plane = fit_plane(corners, i);
    if (!plane) continue;
    double rest = 0.0;
    for (std::size_t j = 0; j < corners.size(); ++j) {
      if (j != i) rest = std::max(rest, plane->distance(corners[j].p));
    }
    rest = std::max(rest, tolerance);
    const double off = plane->distance(corners[i].p);
    if (rest < best_rest || (rest == best_rest && off > best_off)) best = i, best_rest = rest, best_off = off;
  }
  return "polygon is not planar: vertex " + std::to_string(corners[best].number) + " lies " + number(best_off) +
         " units off the plane of the others";
}

/// Every turn must go the same way as the winding, and the turns may add up to one full turn only. Edges are
/// projected onto the plane first, so a polygon twisted within the planarity tolerance still turns exactly once.
std::optional<std::string> convexity_error(const std::vector<Corner>& corners, Vec normal) {
  const std::size_t n = corners.size();
  const auto in_plane = [&](Vec e) { return e - glm::dot(e, normal) * normal; };
  double turned = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec e1 = in_plane(corners[i].p - corners[(i + n - 1) % n].p);
    const Vec e2 = in_plane(corners[(i + 1) % n].p - corners[i].p);
    const double sine = glm::dot(glm::cross(e1, e2), normal);
    turned += std::atan2(sine, glm::dot(e1, e2));
    if (sine < -kConvexTolerance * glm::length(e1) * glm::length(e2) || turned > 2.0 * std::numbers::pi + 1e-3) {
      return "polygon is not convex at vertex " + std::to_string(corners[i].number);
    }
  }
  return std::nullopt;
}

}  // namespace

ShapeResult make_polygon(const std::vector<glm::vec3>& points) {
  if (points.size() < 3)
    return failure("polygon has " + std::to_string(points.size()) + " vertices; it needs at least 3");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!finite(points[i])) return failure("polygon vertex " + std::to_string(i + 1) + " is not finite");
  }
  const std::vector<Corner> corners = distinct_corners(points);
  glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  for (const Corner& c : corners) lo = glm::min(lo, c.p), hi = glm::max(hi, c.p);
  const double size = glm::length(hi - lo);
  const std::optional<Plane> plane = corners.size() < 3 ? std::nullopt : fit_plane(corners);
  if (!plane || glm::length(area_vector(corners)) <= kMinRelativeArea * size * size) {
    return failure("polygon is degenerate (zero area)");
  }
  for (const Corner& c : corners) {
    if (plane->distance(c.p) > kPlanarTolerance * size)
      return failure(non_planar_message(corners, kPlanarTolerance * size));
  }
  if (auto error = convexity_error(corners, plane->normal)) return failure(*error);
  ShapeResult result;
  TriangleSet& set = result.triangles;
  for (const Corner& c : corners) add_vertex(set, c.p);
  for (std::uint32_t i = 1; i + 1 < corners.size(); ++i) {
    // A corner on a straight edge through corner 1 gives a zero-area fan triangle.
    if (!is_degenerate_triangle(set.positions[0], set.positions[i], set.positions[i + 1])) add(set, 0, i, i + 1);
  }
  return result;
}

ShapeResult make_box(glm::vec3 corner1, glm::vec3 corner2) {
  if (!finite(corner1) || !finite(corner2)) return failure("box has a non-finite corner");
  const glm::vec3 lo = glm::min(corner1, corner2), hi = glm::max(corner1, corner2);
  for (int axis = 0; axis < 3; ++axis) {
    if (lo[axis] == hi[axis]) {
      return failure(std::string("box is flat: both corners have ") + "xyz"[axis] + " = " + number(lo[axis]));
    }
  }
  TriangleSet set;
  for (int v = 0; v < 8; ++v) set.positions.emplace_back(v & 1 ? hi.x : lo.x, v & 2 ? hi.y : lo.y, v & 4 ? hi.z : lo.z);
  // Vertex v has bit 0 for x, bit 1 for y, bit 2 for z; each quad is counter-clockwise seen from outside.
  constexpr std::array<std::array<std::uint32_t, 4>, 6> kQuads = {
      {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};
  for (const auto& q : kQuads) {
    add(set, q[0], q[1], q[2]);
    add(set, q[0], q[2], q[3]);
  }
  return checked(std::move(set), "box");
}

namespace {

/// The 12 vertices of an icosahedron on the unit sphere.
std::vector<Vec> icosahedron_vertices() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec> vertices;
  for (double s : {-1.0, 1.0}) {
    for (double t : {-phi, phi}) {
      vertices.insert(vertices.end(), {Vec(s, t, 0), Vec(0, s, t), Vec(t, 0, s)});
    }
  }
  for (Vec& v : vertices) v = glm::normalize(v);
  return vertices;
}

/// The 20 faces: every triple of mutually adjacent vertices, wound to face away from the centre.
std::vector<std::array<std::uint32_t, 3>> icosahedron_faces(const std::vector<Vec>& v) {
  const double min_edge2 = [&] {
    double best = 4.0;
    for (std::size_t j = 1; j < v.size(); ++j) best = std::min(best, glm::dot(v[0] - v[j], v[0] - v[j]));
    return best;
  }();
  auto adjacent = [&](std::size_t i, std::size_t j) { return glm::dot(v[i] - v[j], v[i] - v[j]) < 1.01 * min_edge2; };
  std::vector<std::array<std::uint32_t, 3>> faces;
  for (std::uint32_t i = 0; i < v.size(); ++i) {
    for (std::uint32_t j = i + 1; j < v.size(); ++j) {
      for (std::uint32_t k = j + 1; k < v.size(); ++k) {
        if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(i, k)) continue;
        const bool outward = glm::dot(glm::cross(v[j] - v[i], v[k] - v[i]), v[i] + v[j] + v[k]) > 0.0;
        faces.push_back(outward ? std::array{i, j, k} : std::array{i, k, j});
      }
    }
  }
  return faces;
}

/// Splits every face into four, projecting the new edge midpoints onto the unit sphere; shared edges share
/// their midpoint.
void subdivide(std::vector<Vec>& vertices, std::vector<std::array<std::uint32_t, 3>>& faces) {
  std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    auto [it, inserted] = midpoints.try_emplace(key, static_cast<std::uint32_t>(vertices.size()));
    if (inserted) vertices.push_back(glm::normalize(vertices[a] + vertices[b]));
    return it->second;
  };
  std::vector<std::array<std::uint32_t, 3>> finer;
  finer.reserve(faces.size() * 4);
  for (const auto& [a, b, c] : faces) {
    const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    finer.insert(finer.end(), {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}});
  }
  faces = std::move(finer);
}

}  // namespace

ShapeResult make_sphere(glm::vec3 center, float radius, int subdivisions) {
  if (!finite(center) || !std::isfinite(radius)) return failure("sphere has a non-finite centre or radius");
  if (!(radius > 0.0f)) return failure("sphere radius must be positive, got " + number(radius));
  if (subdivisions < 0 || subdivisions > kMaxSphereSubdivisions) {
    return failure("sphere subdivisions must be between 0 and " + std::to_string(kMaxSphereSubdivisions) + ", got " +
                   std::to_string(subdivisions));
  }
  std::vector<Vec> unit = icosahedron_vertices();
  std::vector<std::array<std::uint32_t, 3>> faces = icosahedron_faces(unit);
  for (int level = 0; level < subdivisions; ++level) subdivide(unit, faces);
  TriangleSet set;
  set.positions.reserve(unit.size());
  for (const Vec& u : unit) set.positions.emplace_back(Vec(center) + double(radius) * u);
  set.indices.reserve(faces.size() * 3);
  for (const auto& [a, b, c] : faces) add(set, a, b, c);
  return checked(std::move(set), "sphere");
}

ShapeResult make_cone(glm::vec3 a, float ra, glm::vec3 b, float rb, int segments, bool open) {
  if (!finite(a) || !finite(b) || !std::isfinite(ra) || !std::isfinite(rb)) {
    return failure("cone has a non-finite end point or radius");
  }
  if (ra < 0.0f) return failure("cone base radius must not be negative, got " + number(ra));
  if (rb < 0.0f) return failure("cone cap radius must not be negative, got " + number(rb));
  if (ra == 0.0f && rb == 0.0f) return failure("cone radii are both 0");
  if (a == b) return failure("cone base and cap points are the same");
  if (auto error = check_segments("cone", segments)) return failure(*error);
  const Vec axis = glm::normalize(Vec(b) - Vec(a));
  const auto [u, v] = basis(axis);
  TriangleSet set;
  const std::vector<std::uint32_t> bottom = add_ring(set, Vec(a), u, v, ra, segments);
  const std::vector<std::uint32_t> top = add_ring(set, Vec(b), u, v, rb, segments);
  add_side(set, bottom, top);
  if (!open && ra > 0.0f) add_cap(set, Vec(a), bottom, true);
  if (!open && rb > 0.0f) add_cap(set, Vec(b), top, false);
  return checked(std::move(set), "cone");
}

ShapeResult make_cylinder(glm::vec3 a, glm::vec3 b, float radius, int segments, bool open) {
  if (!finite(a) || !finite(b) || !std::isfinite(radius))
    return failure("cylinder has a non-finite end point or radius");
  if (!(radius > 0.0f)) return failure("cylinder radius must be positive, got " + number(radius));
  if (a == b) return failure("cylinder base and cap points are the same");
  if (auto error = check_segments("cylinder", segments)) return failure(*error);
  // The parameters are checked above, so the cone can only fail its final single-precision check.
  ShapeResult result = make_cone(a, radius, b, radius, segments, open);
  if (result.error) result.error = "cylinder" + result.error->substr(4);
  return result;
}

ShapeResult make_disc(glm::vec3 center, glm::vec3 normal, float radius, int segments) {
  if (!finite(center) || !finite(normal) || !std::isfinite(radius)) {
    return failure("disc has a non-finite centre, normal or radius");
  }
  if (normal == glm::vec3(0.0f)) return failure("disc normal is zero");
  if (!(radius > 0.0f)) return failure("disc radius must be positive, got " + number(radius));
  if (auto error = check_segments("disc", segments)) return failure(*error);
  const auto [u, v] = basis(glm::normalize(Vec(normal)));
  TriangleSet set;
  const std::vector<std::uint32_t> ring = add_ring(set, Vec(center), u, v, radius, segments);
  add_cap(set, Vec(center), ring, false);
  return checked(std::move(set), "disc");
}

}  // namespace thrifty::lang
