// Solver scaling: a room with an n x n grid of small boxes for growing n, and a "library" hall with 83 long thin
// area lights and about 100k triangles. Prints, per scene, the hierarchy and link counts and the solve time.
// Run: cmake --build build --target bench_solver && build/tests/bench/bench_solver [--quick]
#include <cstdio>
#include <cstring>
#include <string>

#include <glm/geometric.hpp>
#include <tbb/info.h>

#include "lang/scene/scene.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

using namespace thrifty;

namespace {

std::uint32_t material(scene::Scene& s, glm::vec3 diffuse, glm::vec3 emission = glm::vec3(0.0f)) {
  s.materials.push_back({"", diffuse, emission, {}});
  return static_cast<std::uint32_t>(s.materials.size() - 1);
}

void quad(scene::Mesh& m, glm::vec3 o, glm::vec3 u, glm::vec3 v, glm::vec3 front) {
  if (glm::dot(glm::cross(u, v), front) < 0.0f) std::swap(u, v);
  auto b = static_cast<std::uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {o, o + u, o + u + v, o + v});
  m.indices.insert(m.indices.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
}

void box(scene::Mesh& m, glm::vec3 lo, glm::vec3 hi, bool inward) {
  glm::vec3 e = hi - lo, c = 0.5f * (lo + hi);
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec3 u(0.0f), v(0.0f);
    u[(axis + 1) % 3] = e[(axis + 1) % 3];
    v[(axis + 2) % 3] = e[(axis + 2) % 3];
    for (int side = 0; side < 2; ++side) {
      glm::vec3 o = lo;
      if (side == 1) o[axis] = hi[axis];
      glm::vec3 out = o + 0.5f * (u + v) - c;
      quad(m, o, u, v, inward ? -out : out);
    }
  }
}

scene::Mesh& mesh(scene::Scene& s, std::uint32_t mat) {
  s.meshes.emplace_back();
  s.meshes.back().material = mat;
  return s.meshes.back();
}

// A 10 x 3 x 10 room lit by one ceiling panel, with n x n boxes on the floor.
scene::Scene room(int n) {
  scene::Scene s;
  std::uint32_t white = material(s, glm::vec3(0.6f)), red = material(s, glm::vec3(0.6f, 0.2f, 0.2f));
  std::uint32_t lamp = material(s, glm::vec3(0.0f), glm::vec3(5.0f));
  box(mesh(s, white), glm::vec3(0), glm::vec3(10, 3, 10), true);
  quad(mesh(s, lamp), {4, 2.99f, 4}, {2, 0, 0}, {0, 0, 2}, glm::vec3(0, -1, 0));
  scene::Mesh& boxes = mesh(s, red);
  float cell = 9.0f / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      glm::vec3 lo(0.5f + cell * (i + 0.25f), 0.0f, 0.5f + cell * (j + 0.25f));
      box(boxes, lo, lo + glm::vec3(0.5f * cell, 0.3f + 0.4f * ((i + j) % 3) / 2.0f, 0.5f * cell), false);
    }
  return s;
}

// A 120 x 12 x 60 hall: 83 long thin ceiling lights over rows of shelves made of small boxes (~100k triangles).
scene::Scene library() {
  scene::Scene s;
  std::uint32_t wall = material(s, glm::vec3(0.7f)), wood = material(s, glm::vec3(0.5f, 0.35f, 0.2f));
  std::uint32_t lamp = material(s, glm::vec3(0.0f), glm::vec3(8.0f));
  box(mesh(s, wall), glm::vec3(0), glm::vec3(120, 12, 60), true);
  scene::Mesh& lights = mesh(s, lamp);
  for (int k = 0; k < 83; ++k) {
    float x = 2.0f + 116.0f * (k % 42) / 41.0f, z = k < 42 ? 15.0f : 40.0f;
    quad(lights, {x, 11.95f, z}, {0.3f, 0, 0}, {0, 0, 8.0f}, glm::vec3(0, -1, 0));
  }
  scene::Mesh& shelves = mesh(s, wood);
  for (int row = 0; row < 20; ++row)
    for (int col = 0; col < 8; ++col)
      for (int shelf = 0; shelf < 5; ++shelf)
        for (int book = 0; book < 10; ++book) {
          glm::vec3 lo(4.0f + 5.8f * row, 0.2f + 1.6f * shelf, 3.0f + 7.0f * col + 0.6f * book);
          box(shelves, lo, lo + glm::vec3(0.8f, 0.9f + 0.1f * (book % 4), 0.6f), false);
        }
  return s;
}

void run(const char* name, const scene::Scene& s, const scene::RadiositySettings& settings) {
  scene::Diagnostics diagnostics;
  solver::InputGeometry g = solver::build_input_geometry(s, diagnostics);
  scene::Statistics stats;
  solver::solve(g, settings, 1, stats, scene::silent_progress());
  std::printf("%-12s %9.0f %9.0f %10.0f %9.0f %12.0f %8.2f %8.2f %8.2f %8.2f\n", name, stats.get("hr.input_triangles"),
              stats.get("hr.clusters"), stats.get("hr.links"), stats.get("hr.leaves"), stats.get("hr.shadow_rays"),
              stats.get("time.hr.refine"), stats.get("time.hr.visibility"), stats.get("time.hr.solve"),
              stats.get("time.hr.total"));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf("threads: %d\n", tbb::info::default_concurrency());
  std::printf("%-12s %9s %9s %10s %9s %12s %8s %8s %8s %8s\n", "scene", "triangles", "clusters", "links", "leaves",
              "rays", "refine s", "vis s", "solve s", "total s");
  scene::RadiositySettings settings;
  settings.min_area = 0.01;
  for (int n : {4, 8, 16, 32, 64}) {
    if (quick && n > 16) break;
    run(("room-" + std::to_string(n)).c_str(), room(n), settings);
  }
  if (!quick) {
    scene::RadiositySettings hall = settings;
    hall.min_area = 0.05;
    run("library", library(), hall);
  }
  return 0;
}
