#include "hand_solution.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "solver/form_factor.h"

namespace thrifty::gather::testing {
namespace {

void add_square(std::vector<solver::InputTriangle>& tris, glm::vec3 c, float size, bool facing_up, glm::vec3 rho,
                glm::vec3 Be) {
  float h = 0.5f * size;
  glm::vec3 p[4] = {c + glm::vec3(-h, -h, 0), c + glm::vec3(h, -h, 0), c + glm::vec3(h, h, 0), c + glm::vec3(-h, h, 0)};
  int order[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (auto& o : order) {
    solver::InputTriangle t;
    t.p[0] = p[o[0]];
    t.p[1] = facing_up ? p[o[1]] : p[o[2]];
    t.p[2] = facing_up ? p[o[2]] : p[o[1]];
    t.normal = glm::normalize(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
    t.area = 0.5f * size * size;
    t.rho = rho;
    t.Be = Be;
    tris.push_back(t);
  }
}

solver::Node leaf_node(const solver::InputTriangle& t, std::uint32_t index) {
  solver::Node n;
  n.kind = solver::NodeKind::surface;
  n.parent = 0;
  n.input_triangle = index;
  for (int i = 0; i < 3; ++i) n.corner[i] = t.p[i];
  n.normal = t.normal;
  n.area = t.area;
  n.centroid = (t.p[0] + t.p[1] + t.p[2]) / 3.0f;
  n.radius = 0.0f;
  for (int i = 0; i < 3; ++i) n.radius = std::max(n.radius, glm::length(t.p[i] - n.centroid));
  n.box_lo = glm::min(glm::min(t.p[0], t.p[1]), t.p[2]);
  n.box_hi = glm::max(glm::max(t.p[0], t.p[1]), t.p[2]);
  n.rho = t.rho;
  n.Be = t.Be;
  n.B = t.Be;
  return n;
}

// Stratified visibility between two triangles, as the solver measures it (docs/solver.md S2).
solver::Link measure_link(const solver::RayTracer& tracer, const solver::Node& r, const solver::Node& s, int rays) {
  solver::Link l;
  l.F = solver::point_to_triangle_form_factor(r.centroid, r.normal, s.corner[0], s.corner[1], s.corner[2]);
  int side = std::max(1, static_cast<int>(std::sqrt(static_cast<float>(rays)))), blocked = 0, n = side * side;
  for (int i = 0; i < n; ++i) {
    float a = (i % side + 0.5f) / side, b = (i / side + 0.5f) / side;
    if (a + b > 1.0f) a = 1.0f - a, b = 1.0f - b;
    float c = ((i * 7) % n + 0.5f) / n, d = ((i * 3) % n + 0.5f) / n;
    if (c + d > 1.0f) c = 1.0f - c, d = 1.0f - d;
    glm::vec3 x = r.corner[0] + a * (r.corner[1] - r.corner[0]) + b * (r.corner[2] - r.corner[0]);
    glm::vec3 y = s.corner[0] + c * (s.corner[1] - s.corner[0]) + d * (s.corner[2] - s.corner[0]);
    if (tracer.occluded(x, y)) {
      ++blocked;
      solver::Hit h = tracer.nearest_blocker_to_end(y, x);
      if (h.valid && !l.has_blocker) {
        l.has_blocker = true;
        l.blocker = x + h.t * (y - x);  // t runs from the receiver end, in units of the segment
      }
    }
  }
  l.V = 1.0f - static_cast<float>(blocked) / n;
  l.partial = blocked > 0 && blocked < n;
  return l;
}

}  // namespace

HandScene make_hand_scene(const HandSceneSpec& spec) {
  HandScene scene;
  std::vector<solver::InputTriangle> tris;
  const int g = spec.grid;
  std::vector<glm::vec3> grid_points;
  for (int j = 0; j <= g; ++j)
    for (int i = 0; i <= g; ++i) grid_points.emplace_back(-1.0f + 2.0f * i / g, -1.0f + 2.0f * j / g, 0.0f);
  std::vector<std::uint32_t> indices;
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i) {
      std::uint32_t a = j * (g + 1) + i, b = a + 1, c = a + g + 2, d = a + g + 1;
      for (auto tri : {std::array<std::uint32_t, 3>{a, b, c}, std::array<std::uint32_t, 3>{a, c, d}}) {
        solver::InputTriangle t;
        for (int k = 0; k < 3; ++k) t.p[k] = grid_points[tri[k]], indices.push_back(tri[k]);
        t.normal = glm::vec3(0, 0, 1);
        t.area = 2.0f / (g * g);
        t.rho = spec.rho;
        tris.push_back(t);
      }
    }
  const std::size_t floor_count = tris.size();
  for (const SquareLight& L : spec.lights)
    add_square(tris, L.centre, L.size, false, glm::vec3(0.0f), glm::pi<float>() * L.radiance);
  const std::size_t light_end = tris.size();
  if (spec.occluder_centre) add_square(tris, *spec.occluder_centre, spec.occluder_size, true, glm::vec3(0), glm::vec3(0));

  std::vector<glm::vec3> corners;
  for (const auto& t : tris) corners.insert(corners.end(), {t.p[0], t.p[1], t.p[2]});
  scene.geometry = std::make_unique<solver::InputGeometry>(
      solver::InputGeometry{tris, solver::RayTracer(corners), glm::vec3(-1, -1, 0), glm::vec3(1, 1, 2)});

  solver::Solution& sol = scene.solution;
  solver::Node root;
  root.kind = solver::NodeKind::cluster;
  root.first_child = 1;
  root.child_count = static_cast<std::uint32_t>(tris.size());
  root.member_count = static_cast<std::uint32_t>(tris.size());
  root.box_lo = glm::vec3(-1, -1, 0);
  root.box_hi = glm::vec3(1, 1, 2);
  sol.nodes.push_back(root);
  for (std::uint32_t i = 0; i < tris.size(); ++i) {
    sol.nodes.push_back(leaf_node(tris[i], i));
    sol.cluster_members.push_back(i);
    sol.triangle_root.push_back(i + 1);
  }
  sol.root = 0;
  sol.link_offsets.assign(sol.nodes.size() + 1, 0);
  for (std::uint32_t r = 0; r < floor_count; ++r) {
    glm::vec3 H(0.0f);
    for (std::uint32_t s = floor_count; s < light_end; ++s) {
      solver::Link l = measure_link(scene.geometry->tracer, sol.nodes[r + 1], sol.nodes[s + 1], spec.shadow_rays);
      l.receiver = r + 1;
      l.sender = s + 1;
      if (!(l.F > 0.0f)) continue;
      H += l.F * l.V * sol.nodes[s + 1].B;
      sol.links.push_back(l);
    }
    sol.nodes[r + 1].H = H;
    sol.nodes[r + 1].B = spec.rho * H;
    sol.link_offsets[r + 2] = static_cast<std::uint32_t>(sol.links.size());
  }
  for (std::size_t i = floor_count + 2; i < sol.link_offsets.size(); ++i) sol.link_offsets[i] = sol.link_offsets[i - 1];
  solver::LeafMesh& mesh = sol.leaf_mesh;
  mesh.positions = grid_points;
  mesh.indices = indices;
  for (std::uint32_t t = 0; t < floor_count; ++t) mesh.element.push_back(t + 1), scene.floor_triangles.push_back(t);
  mesh.vertex_B.assign(grid_points.size(), glm::vec3(0.0f));
  std::vector<float> count(grid_points.size(), 0.0f);
  for (std::uint32_t t = 0; t < floor_count; ++t)
    for (int k = 0; k < 3; ++k) mesh.vertex_B[indices[3 * t + k]] += sol.nodes[t + 1].B, count[indices[3 * t + k]] += 1;
  for (std::size_t v = 0; v < grid_points.size(); ++v) mesh.vertex_B[v] /= std::max(1.0f, count[v]);
  return scene;
}

solver::Node surface(glm::vec3 a, glm::vec3 b, glm::vec3 c, solver::NodeId parent, std::uint32_t input) {
  solver::Node n;
  n.kind = solver::NodeKind::surface;
  n.parent = parent;
  n.input_triangle = input;
  n.corner[0] = a, n.corner[1] = b, n.corner[2] = c;
  n.normal = glm::normalize(glm::cross(b - a, c - a));
  n.area = 0.5f * glm::length(glm::cross(b - a, c - a));
  n.centroid = (a + b + c) / 3.0f;
  n.radius = std::max({glm::length(a - n.centroid), glm::length(b - n.centroid), glm::length(c - n.centroid)});
  n.box_lo = glm::min(glm::min(a, b), c);
  n.box_hi = glm::max(glm::max(a, b), c);
  n.rho = glm::vec3(0.5f);
  return n;
}

}  // namespace thrifty::gather::testing
