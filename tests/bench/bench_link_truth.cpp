// Where the radiosity solution loses light: every link into a surface receiver is compared with the truth of
// its transport, the area-averaged form factor times visibility of the sender's surfaces as seen from the
// receiver, measured with cosine-weighted rays from stratified points on the receiver. The deficit
// A_r (F V - truth) B_s is summed by kind of link, so the kind of link that loses (or spreads) light shows.
// For a furnace scene (one material everywhere) it also prints the leaves' B against the exact Be / (1 - rho)
// and the darkest leaves; DUMP=k lists the links of the k-th darkest; TOP=k the k fully blocked links whose truth
// says they lose the most (the worst of many links each measured by few rays: expect noise among them).
// PROBE="x y z" dumps the leaf nearest that point (its exposed share, its links); with PROBE_RAYS=N also its
// links' view and light against N cosine rays, lamps apart, and its closure figures. LEAF_TRUTH=k prices every
// leaf's irradiance with k rays (LEAF_LIST=1 prints each leaf's loss). docs/solver.md S6 has what it found.
// Run: cmake --build build --target bench_link_truth && build/tests/bench/bench_link_truth SCENE [--rays N]
//      [--error E] [--min-area A]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "lang/numerics/counter_stream.h"
#include "lang/numerics/hash.h"
#include "lang/numerics/luminance.h"
#include "lang/numerics/square_maps.h"
#include "lang/parse.h"
#include "lang/scene/progress.h"
#include "solver/input_geometry.h"
#include "solver/seen_parts.h"
#include "solver/solution.h"

using namespace thrifty;
using solver::Node;
using solver::NodeId;
using solver::NodeKind;

namespace {

using Stream = numerics::CounterStream;

// True if p (in the input triangle's plane) lies inside surface node s.
bool inside(const Node& s, glm::vec3 p) {
  glm::vec3 n = glm::cross(s.corner[1] - s.corner[0], s.corner[2] - s.corner[0]);
  for (int i = 0; i < 3; ++i) {
    glm::vec3 e = s.corner[(i + 1) % 3] - s.corner[i];
    if (glm::dot(glm::cross(e, p - s.corner[i]), n) < -1e-7f * glm::dot(n, n)) return false;
  }
  return true;
}

struct Owner {
  const solver::Solution& sol;
  std::vector<NodeId> cluster_of;  // per input triangle: position in cluster_members
  bool holds(NodeId s, std::uint32_t triangle, glm::vec3 p) const {
    const Node& n = sol.nodes[s];
    if (n.kind == NodeKind::surface) return n.input_triangle == triangle && inside(n, p);
    std::uint32_t k = cluster_of[triangle];
    return k >= n.first_member && k < n.first_member + n.member_count;
  }
};

struct Tally {
  double count = 0, area_fv = 0, area_truth = 0, power_deficit = 0;
  double seen_excess = 0;  // A_r (F V Y(B_s) - mean over the rays of Y(B) of the leaf each ray meets)
  double received = 0;     // A_r F V Y(B_s): the power the links bring
  double child_excess = 0; // as seen_excess, had each link priced its rays with the B of the sender's child hit
};

// The leaf of input triangle `triangle` that holds p (the solver's own descent).
NodeId leaf_at(const solver::Solution& sol, std::uint32_t triangle, glm::vec3 p) {
  return solver::leaf_containing(sol, sol.triangle_root[triangle], p);
}

std::string kind_of(const solver::Solution& sol, const solver::Link& l, const Node& r) {
  const Node& s = sol.nodes[l.sender];
  std::string k = s.kind == NodeKind::cluster ? "surf<-clus" : "surf<-surf";
  k += l.partial ? " partial" : (l.V > 0 ? " visible" : " blocked");
  float d = glm::length(s.centroid - r.centroid);
  float size = std::max(r.radius, s.radius);
  k += d < 2 * size ? " near" : " far";
  return k;
}


// The tracer's epsilon over a surface node (its largest at the node's corners): the probes' offset along n.
float epsilon_of(const solver::InputGeometry& geometry, const Node& n) {
  return geometry.tracer.epsilon_on(n.corner, n.input_triangle);
}

void print_node(const char* what, const Node& n) {
  std::printf("      %s: (%.4f %.4f %.4f) (%.4f %.4f %.4f) (%.4f %.4f %.4f) n (%.3f %.3f %.3f)\n", what, n.corner[0].x,
              n.corner[0].y, n.corner[0].z, n.corner[1].x, n.corner[1].y, n.corner[1].z, n.corner[2].x, n.corner[2].y,
              n.corner[2].z, n.normal.x, n.normal.y, n.normal.z);
}

// DUMP=k: for the k-th darkest leaf, every link into it and its ancestors, then 64 cosine-weighted rays from its
// centroid with the link that carries each hit (or NOT COVERED).
void dump_leaf(const solver::InputGeometry& geometry, const Owner& owner, NodeId id) {
  const solver::Solution& sol = owner.sol;
  const Node& n = sol.nodes[id];
  for (NodeId a = id; a != solver::kNoNode; a = sol.nodes[a].parent)
    for (const solver::Link& l : sol.links_into(a)) {
      const Node& sn = sol.nodes[l.sender];
      std::printf("    at %u (%s, area %.2e) <- %u %s tri %u area %.2e c (%.3f %.3f %.3f) r %.3f: F %.4f [%.4f %.4f] "
                  "V %.3f%s\n", a, sol.nodes[a].kind == NodeKind::surface ? "surf" : "clus", sol.nodes[a].area,
                  l.sender, sn.kind == NodeKind::surface ? "surf" : "clus", sn.input_triangle, sn.area,
                  sn.centroid.x, sn.centroid.y, sn.centroid.z, sn.radius, l.F, l.Fmin, l.Fmax, l.V,
                  l.partial ? " partial" : "");
    }
  const float eps = epsilon_of(geometry, n);
  Stream rng(777, numerics::kGoldenGamma, 1);
  int covered = 0, uncovered = 0;
  for (int q = 0; q < 64; ++q) {
    glm::vec3 d = numerics::cosine_direction(n.normal, rng.uniform2());
    glm::vec3 x = n.centroid + eps * n.normal;
    solver::Hit hit = geometry.tracer.intersect(x, d);
    if (!hit.valid) continue;
    glm::vec3 p = x + hit.t * d;
    const solver::Link* by = nullptr;
    NodeId at = solver::kNoNode;
    for (NodeId a = id; a != solver::kNoNode && !by; a = sol.nodes[a].parent)
      for (const solver::Link& l : sol.links_into(a))
        if (owner.holds(l.sender, hit.triangle, p)) {
          by = &l, at = a;
          break;
        }
    if (!by) {
      if (++uncovered < 6) std::printf("    ray %d: tri %u at (%.4f %.4f %.4f) NOT COVERED\n", q, hit.triangle, p.x, p.y, p.z);
      continue;
    }
    if (covered++ == 0) {
      print_node("receiver", sol.nodes[at]);
      print_node("sender", sol.nodes[by->sender]);
    }
    if (q < 6)
      std::printf("    ray %d: tri %u at (%.4f %.4f %.4f) by link %u <- %u F %.4f V %.3f\n", q, hit.triangle, p.x, p.y,
                  p.z, at, by->sender, by->F, by->V);
  }
  std::printf("    covered %d uncovered %d\n", covered, uncovered);
  if (const char* pr = std::getenv("PROBE_RAYS")) {
    // Per link into the leaf or an ancestor: F V against the share of N cosine rays from the leaf it carries.
    const int N = std::atoi(pr);
    std::vector<std::pair<NodeId, const solver::Link*>> all;
    for (NodeId a = id; a != solver::kNoNode; a = sol.nodes[a].parent)
      for (const solver::Link& l : sol.links_into(a)) all.push_back({a, &l});
    std::vector<int> hits(all.size(), 0);
    int lamp_hits = 0;
    double t_lamp = 0, t_other = 0;  // the rays' irradiance, priced with the B of the leaf each meets
    Stream r2(4242, numerics::kGoldenGamma, 1);
    for (int q = 0; q < N; ++q) {
      float a = r2.uniform(), b = r2.uniform();
      if (a + b > 1) a = 1 - a, b = 1 - b;
      glm::vec3 x = n.corner[0] + a * (n.corner[1] - n.corner[0]) + b * (n.corner[2] - n.corner[0]) + eps * n.normal;
      glm::vec3 d = numerics::cosine_direction(n.normal, r2.uniform2());
      solver::Hit hit = geometry.tracer.intersect(x, d);
      if (!hit.valid || glm::dot(geometry.triangles[hit.triangle].normal, d) > 0) continue;
      glm::vec3 p = x + hit.t * d;
      const bool lamp = geometry.triangles[hit.triangle].Be.y > 0;
      if (lamp) ++lamp_hits;
      for (std::size_t k = 0; k < all.size(); ++k)
        if (owner.holds(all[k].second->sender, hit.triangle, p)) { ++hits[k]; break; }
      NodeId leaf = leaf_at(sol, hit.triangle, p);
      if (leaf != solver::kNoNode) (lamp ? t_lamp : t_other) += sol.nodes[leaf].B.y / N;
    }
    double h_lamp = 0, h_other = 0;
    for (const auto& [a, l] : all) {
      const Node& sn = sol.nodes[l->sender];
      (sn.Be.y > 0 ? h_lamp : h_other) += l->F * l->V * sn.B.y;
    }
    std::printf("    H solution %.3f; links F V B: lamp %.3f other %.3f (sum %.3f); rays: lamp %.3f other %.3f (sum %.3f); "
                "closure filled %.4f met_B %.3f\n", (n.B.y - n.Be.y) / n.rho.y, h_lamp, h_other, h_lamp + h_other, t_lamp,
                t_other, t_lamp + t_other, sol.closure.filled.empty() ? -1.0f : sol.closure.filled[id],
                sol.closure.met_B.empty() ? -1.0f : sol.closure.met_B[id].y);
    double fv_lamp = 0, truth_lamp = 0, fv_all = 0;
    for (std::size_t k = 0; k < all.size(); ++k) {
      const solver::Link& l = *all[k].second;
      const Node& sn = sol.nodes[l.sender];
      bool lamp = sn.Be.y > 0;
      fv_all += l.F * l.V;
      if (lamp) fv_lamp += l.F * l.V, truth_lamp += double(hits[k]) / N;
    }
    std::printf("    lamp links: sum F V %.4f, their rays %.4f, rays meeting any lamp %.4f; all links F V %.4f\n", fv_lamp,
                truth_lamp, double(lamp_hits) / N, fv_all);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_link_truth SCENE [--rays N] [--error E] [--min-area A]\n");
    return 2;
  }
  int rays = 256;
  lang::ParseResult parsed = lang::parse_file(argv[1]);
  if (!parsed.ok()) {
    std::fprintf(stderr, "parse failed\n");
    return 2;
  }
  scene::RadiositySettings settings = parsed.scene.settings.radiosity;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--rays")) rays = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--error")) settings.error = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--min-area")) settings.min_area = std::atof(argv[i + 1]);
  }
  scene::Diagnostics diagnostics;
  solver::InputGeometry geometry = solver::build_input_geometry(parsed.scene, diagnostics);
  scene::Statistics stats;
  scene::Progress progress;
  solver::Solution sol = solver::solve(geometry, settings, 1, stats, progress);
  Owner owner{sol, std::vector<NodeId>(geometry.triangles.size(), 0)};
  for (std::uint32_t k = 0; k < sol.cluster_members.size(); ++k) owner.cluster_of[sol.cluster_members[k]] = k;

  std::map<std::string, Tally> tallies;
  struct Worst { double deficit; NodeId r; solver::Link link; };
  std::vector<Worst> worst;
  Stream rng(12345, numerics::kGoldenGamma, 1);
  for (NodeId r = 0; r < sol.nodes.size(); ++r) {
    const Node& rn = sol.nodes[r];
    auto links = sol.links_into(r);
    if (links.empty()) continue;
    if (rn.kind != NodeKind::surface) {
      Tally& tally = tallies["clus<-any (not checked)"];
      for (const solver::Link& link : links) tally.count += 1, tally.area_fv += rn.area * link.F * link.V;
      continue;
    }
    std::vector<int> hits(links.size(), 0);
    std::vector<double> seen(links.size(), 0.0);  // sum over the rays of Y(B) at the leaf each meets
    std::vector<double> seen_child(links.size(), 0.0);  // the same with the B of the sender's child it meets
    const glm::vec3 n = rn.normal;
    for (int k = 0; k < rays; ++k) {
      float a = rng.uniform(), b = rng.uniform();
      if (a + b > 1) a = 1 - a, b = 1 - b;
      glm::vec3 x = rn.corner[0] + a * (rn.corner[1] - rn.corner[0]) + b * (rn.corner[2] - rn.corner[0]);
      glm::vec3 d = numerics::cosine_direction(n, rng.uniform2());
      solver::Hit hit = geometry.tracer.intersect(x + epsilon_of(geometry, rn) * n, d);
      if (!hit.valid) continue;
      const solver::InputTriangle& tri = geometry.triangles[hit.triangle];
      if (glm::dot(tri.normal, d) > 0) continue;  // a back face: it sends nothing
      glm::vec3 p = x + epsilon_of(geometry, rn) * n + hit.t * d;
      NodeId leaf = leaf_at(sol, hit.triangle, p);
      double Yhit = leaf == solver::kNoNode ? 0.0 : numerics::luminance(sol.nodes[leaf].B);
      for (std::size_t l = 0; l < links.size(); ++l)
        if (owner.holds(links[l].sender, hit.triangle, p)) {
          ++hits[l], seen[l] += Yhit;
          const Node& sn = sol.nodes[links[l].sender];
          NodeId child = links[l].sender;
          for (std::uint32_t c = 0; c < sn.child_count; ++c)
            if (owner.holds(sn.first_child + c, hit.triangle, p)) child = sn.first_child + c;
          seen_child[l] += numerics::luminance(sol.nodes[child].B);
        }
    }
    for (std::size_t l = 0; l < links.size(); ++l) {
      const solver::Link& link = links[l];
      double truth = static_cast<double>(hits[l]) / rays;
      double fv = static_cast<double>(link.F) * link.V;
      const Node& s = sol.nodes[link.sender];
      double Y = numerics::luminance(s.B);
      Tally& tally = tallies[kind_of(sol, link, rn)];
      tally.count += 1;
      tally.area_fv += rn.area * fv;
      tally.area_truth += rn.area * truth;
      tally.power_deficit += rn.area * (fv - truth) * Y;
      tally.seen_excess += rn.area * (fv * Y - seen[l] / rays);
      tally.received += rn.area * fv * Y;
      tally.child_excess += rn.area * (seen_child[l] - seen[l]) / rays;
      if (std::getenv("TOP") && link.V == 0 && !link.partial) worst.push_back({rn.area * (fv - truth) * Y, r, link});
    }
  }
  std::sort(worst.begin(), worst.end(), [](const auto& a, const auto& b) { return a.deficit < b.deficit; });
  for (std::size_t k = 0; k < std::min<std::size_t>(worst.size(), std::getenv("TOP") ? std::atoi(std::getenv("TOP")) : 0); ++k) {
    const auto& w = worst[k];
    std::printf("blocked link %zu: excess %.3e F %.4f [%.4f %.4f]\n", k, w.deficit, w.link.F, w.link.Fmin, w.link.Fmax);
    print_node("receiver", sol.nodes[w.r]);
    print_node("sender", sol.nodes[w.link.sender]);
  }
  double total_area = 0;
  for (const auto& t : geometry.triangles) total_area += t.area;
  std::printf("%s: %zu links, total area %.3f\n", argv[1], sol.links.size(), total_area);
  // "power excess" prices each link's F V error with the sender's mean B; "seen excess" compares the link's F V
  // Y(B_s) with the B of the leaves its rays actually meet, so it also shows where the part of a sender a receiver
  // sees is brighter or darker than the sender's mean (a cluster whose lit outside hides a dark inside).
  std::printf("%-30s %9s %12s %12s %14s %14s %14s\n", "kind", "links", "sum A F V", "sum A truth", "power excess",
              "seen excess", "child excess");
  Tally all;
  for (const auto& [k, t] : tallies) {
    std::printf("%-30s %9.0f %12.5f %12.5f %14.5f %14.5f %14.5f\n", k.c_str(), t.count, t.area_fv, t.area_truth,
                t.power_deficit, t.seen_excess, t.child_excess);
    all.power_deficit += t.power_deficit, all.seen_excess += t.seen_excess, all.received += t.received;
    all.child_excess += t.child_excess;
  }
  std::printf("%-30s %9s %12s %12s %14.5f %14.5f %14.5f  of %.5f received by surfaces\n", "all", "", "", "",
              all.power_deficit, all.seen_excess, all.child_excess, all.received);
  // For a furnace (one material everywhere): the leaves' B against the exact Be / (1 - rho).
  std::vector<std::pair<double, double>> leaves;  // (B / exact, area)
  std::vector<std::pair<double, NodeId>> darkest;
  double sum_area = 0, sum_ratio = 0;
  for (const Node& n : sol.nodes) {
    if (n.kind != NodeKind::surface || !n.is_leaf() || !(n.rho.y < 1.0f)) continue;
    double exact = numerics::luminance(n.Be) / (1.0 - n.rho.y);
    double Y = numerics::luminance(n.B);
    if (!(exact > 0)) continue;
    // A face pressed against another (a board's bottom on the floor) exchanges nothing and is never seen: a ray
    // along its normal leaves the closed room or meets a back face at once.
    solver::Hit probe = geometry.tracer.intersect(n.centroid + epsilon_of(geometry, n) * n.normal, n.normal);
    if (!probe.valid || probe.t < 10 * epsilon_of(geometry, n) ||
        glm::dot(geometry.triangles[probe.triangle].normal, n.normal) > 0)
      continue;
    leaves.push_back({Y / exact, n.area});
    darkest.push_back({Y / exact, static_cast<NodeId>(&n - sol.nodes.data())});
    sum_area += n.area;
    sum_ratio += n.area * Y / exact;
  }
  std::sort(leaves.begin(), leaves.end());
  double acc = 0, p1 = 0, p5 = 0;
  for (auto [ratio, area] : leaves) {
    acc += area;
    if (p1 == 0 && acc >= 0.01 * sum_area) p1 = ratio;
    if (p5 == 0 && acc >= 0.05 * sum_area) { p5 = ratio; break; }
  }
  std::sort(darkest.begin(), darkest.end());
  const int dump = std::getenv("DUMP") ? std::atoi(std::getenv("DUMP")) : -1;
  for (std::size_t k = 0; k < std::min<std::size_t>(darkest.size(), 8); ++k) {
    NodeId id = darkest[k].second;
    const Node& n = sol.nodes[id];
    double surface_fv = 0, cluster_fv = 0;
    int surface_links = 0, cluster_links = 0;
    for (NodeId a = id; a != solver::kNoNode; a = sol.nodes[a].parent)
      for (const solver::Link& l : sol.links_into(a)) {
        if (sol.nodes[a].kind == NodeKind::surface) surface_fv += l.F * l.V, ++surface_links;
        else cluster_fv += l.F * l.V, ++cluster_links;
      }
    std::printf("  B/exact %.3f area %.2e at (%.3f %.3f %.3f) n (%.2f %.2f %.2f) tri %u: %d surface links F V %.3f, "
                "%d cluster links F V %.3f\n", darkest[k].first, n.area, n.centroid.x, n.centroid.y, n.centroid.z,
                n.normal.x, n.normal.y, n.normal.z, n.input_triangle, surface_links, surface_fv, cluster_links,
                cluster_fv);
    if (dump == static_cast<int>(k)) dump_leaf(geometry, owner, id);
  }
  if (const char* probe = std::getenv("PROBE")) {  // PROBE="x y z": the leaf nearest that point, dumped
    glm::vec3 at(0.0f);
    std::sscanf(probe, "%f %f %f", &at.x, &at.y, &at.z);
    NodeId best = solver::kNoNode;
    float best_d = std::numeric_limits<float>::infinity();
    for (NodeId id = 0; id < sol.nodes.size(); ++id) {
      const Node& n = sol.nodes[id];
      if (n.kind != NodeKind::surface || !n.is_leaf()) continue;
      float d = glm::length(n.centroid - at);
      if (d < best_d) best_d = d, best = id;
    }
    if (best != solver::kNoNode) {
      const Node& n = sol.nodes[best];
      std::printf("probe: leaf %u at (%.3f %.3f %.3f) n (%.2f %.2f %.2f) B/exact %.3f\n", best, n.centroid.x, n.centroid.y,
                  n.centroid.z, n.normal.x, n.normal.y, n.normal.z,
                  numerics::luminance(n.B) * (1.0 - n.rho.y) / numerics::luminance(n.Be));
      solver::OpenProbes op = solver::open_probes(geometry, n);
      std::printf("  corners (%.4f %.4f %.4f) (%.4f %.4f %.4f) (%.4f %.4f %.4f) exposed share %.3f, %zu open probes, H %.4f\n",
                  n.corner[0].x, n.corner[0].y, n.corner[0].z, n.corner[1].x, n.corner[1].y, n.corner[1].z, n.corner[2].x,
                  n.corner[2].y, n.corner[2].z, op.share, op.points.size(), (n.B.y - n.Be.y) / n.rho.y);
      for (std::size_t k = 0; k < std::min<std::size_t>(4, op.points.size()); ++k)
        std::printf("    open probe (%.4f %.4f %.4f)\n", op.points[k].x, op.points[k].y, op.points[k].z);
      dump_leaf(geometry, owner, best);
    }
  }
  if (std::getenv("LEAF_TRUTH")) {
    // Every leaf's irradiance against the truth given the solution's own B: cosine-weighted rays from stratified
    // points on the leaf, each priced with the B of the leaf it meets (0 on a back face). The reflected power
    // rho (H_true - H) is summed by object (the `name` of its mesh, else its line), largest loss first.
    const int n_rays = std::atoi(std::getenv("LEAF_TRUTH"));
    std::map<std::string, std::pair<double, double>> by_object;  // name -> (loss, true reflected power)
    double loss = 0, truth_power = 0;
    for (NodeId id = 0; id < sol.nodes.size(); ++id) {
      const Node& n = sol.nodes[id];
      if (n.kind != NodeKind::surface || !n.is_leaf() || !(n.rho.y > 0)) continue;
      double sum = 0;
      for (int k = 0; k < n_rays; ++k) {
        float a = rng.uniform(), b = rng.uniform();
        if (a + b > 1) a = 1 - a, b = 1 - b;
        glm::vec3 x = n.corner[0] + a * (n.corner[1] - n.corner[0]) + b * (n.corner[2] - n.corner[0]);
        glm::vec3 d = numerics::cosine_direction(n.normal, rng.uniform2());
        solver::Hit hit = geometry.tracer.intersect(x + epsilon_of(geometry, n) * n.normal, d);
        if (!hit.valid || glm::dot(geometry.triangles[hit.triangle].normal, d) > 0) continue;
        NodeId leaf = leaf_at(sol, hit.triangle, x + epsilon_of(geometry, n) * n.normal + hit.t * d);
        if (leaf != solver::kNoNode) sum += sol.nodes[leaf].B.y;
      }
      const double H_true = sum / n_rays, H = (n.B.y - n.Be.y) / n.rho.y;
      const scene::Mesh& mesh = parsed.scene.meshes[geometry.triangles[n.input_triangle].mesh];
      std::string name = mesh.name.empty() ? "line " + std::to_string(mesh.where.position.line) : mesh.name;
      auto& t = by_object[name];
      t.first += n.area * n.rho.y * (H_true - H);
      t.second += n.area * n.rho.y * H_true;
      loss += n.area * n.rho.y * (H_true - H);
      truth_power += n.area * n.rho.y * H_true;
      if (std::getenv("LEAF_LIST"))
        std::printf("leafloss %u %.6e %.4f %.4f %.4f n %.0f %.0f %.0f H %.4f Htrue %.4f A %.4e\n", id, n.area * n.rho.y * (H_true - H),
                    n.centroid.x, n.centroid.y, n.centroid.z, n.normal.x, n.normal.y, n.normal.z, H, H_true, n.area);
    }
    std::vector<std::pair<double, std::string>> order;
    for (const auto& [k, v] : by_object) order.push_back({-v.first, k});
    std::sort(order.begin(), order.end());
    std::printf("leaf truth (%d rays a leaf): reflected power lost %.4f of %.4f (%.2f%%); by object:\n", n_rays, loss,
                truth_power, 100 * loss / truth_power);
    for (std::size_t k = 0; k < std::min<std::size_t>(order.size(), 12); ++k) {
      const auto& v = by_object[order[k].second];
      std::printf("  %-28s lost %.4f of %.4f (%.1f%% of its own, %.2f%% of all)\n", order[k].second.c_str(), v.first,
                  v.second, 100 * v.first / v.second, 100 * v.first / truth_power);
    }
  }
  {
    // In a closed room every watt that leaves a surface lands on one: sum A H over the leaves must equal sum A B.
    // H is read back from B = Be + rho H (green channel; leaves with rho = 0, the lamps, receive little).
    double arrived = 0, left = 0;
    for (const Node& n : sol.nodes) {
      if (n.kind != NodeKind::surface || !n.is_leaf()) continue;
      left += n.area * n.B.y;
      if (n.rho.y > 0) arrived += n.area * (n.B.y - n.Be.y) / n.rho.y;
    }
    std::printf("closed-room balance: sum A H / sum A B = %.4f (1 in a closed room)\n", arrived / left);
    {
      // The same sum over the exposed part of each leaf only: 64 stratified points, each pressed when a ray along
      // the normal meets a back first (the point lies inside a solid).
      double exposed_B = 0;
      for (const Node& n : sol.nodes) {
        if (n.kind != NodeKind::surface || !n.is_leaf()) continue;
        int open = 0;
        for (int i = 0; i < 8; ++i)
          for (int j = 0; j < 8; ++j) {
            float a = (i + 0.5f) / 8, b = (j + 0.5f) / 8;
            if (a + b > 1) a = 1 - a, b = 1 - b;
            glm::vec3 x = n.corner[0] + a * (n.corner[1] - n.corner[0]) + b * (n.corner[2] - n.corner[0]);
            solver::Hit h = geometry.tracer.intersect(x + epsilon_of(geometry, n) * n.normal, n.normal);
            if (h.valid && glm::dot(geometry.triangles[h.triangle].normal, n.normal) > 0) continue;
            ++open;
          }
        exposed_B += n.area * n.B.y * open / 64.0;
      }
      double emitted = 0;
      for (const auto& t : geometry.triangles) emitted += t.area * t.Be.y;
      std::printf("exposed sum A B / (sum A Be / (1 - rho)) = %.4f\n", exposed_B * (1 - geometry.triangles[0].rho.y) / emitted);
    }
    // With one reflectance everywhere a closed room holds sum A B = sum A Be / (1 - rho) exactly.
    double emitted = 0;
    for (const auto& t : geometry.triangles) emitted += t.area * t.Be.y;
    std::printf("sum A B / (sum A Be / (1 - rho)) = %.4f (1 in a closed room of one reflectance rho = %.3f)\n",
                left * (1 - geometry.triangles[0].rho.y) / emitted, geometry.triangles[0].rho.y);
  }
  if (sum_area > 0)
    std::printf("furnace leaves: area-weighted B / exact %.4f, darkest 1%% of area %.4f, 5%% %.4f\n",
                sum_ratio / sum_area, p1, p5);
  return 0;
}
