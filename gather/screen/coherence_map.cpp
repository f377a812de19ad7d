#include "gather/screen/coherence_map.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "gather/image/cielab.h"

namespace thrifty::gather {
namespace {

constexpr float kSameNormal = 0.999f;     // cosine between the normals of one plane's hits
constexpr float kPlaneDistance = 1e-3f;   // off-plane distance allowed, relative to the distance from the eye
constexpr float kCornerSpread = 4.0f;     // JNDs a block's corners may differ by, if its centre confirms the fit

// The subsample coordinate of lattice index a along an axis of `pixels` pixels: a block of `block` pixels apart,
// the last one clamped to the last subsample (so every block has two corners, the last maybe a narrow one).
std::vector<int> lattice_coordinates(int pixels, int block, int n) {
  const int blocks = (pixels + block - 1) / block, last = pixels * n - 1;
  std::vector<int> c(static_cast<std::size_t>(blocks) + 1);
  for (int a = 0; a <= blocks; ++a) c[a] = std::min(a * block * n, last);
  return c;
}

// Both hits on one plane, or both missing the scene.
bool same_surface(const SurfaceSample& a, const SurfaceSample& b) {
  if (a.hit.shaded() != b.hit.shaded()) return false;
  if (!a.hit.shaded()) return true;
  if (glm::dot(a.normal, b.normal) < kSameNormal) return false;
  return std::fabs(glm::dot(a.normal, b.hit.point - a.hit.point)) <= kPlaneDistance * std::max(a.hit.t, b.hit.t);
}

// The evaluated lattice: hits, radiance and cost per point, row-major.
struct Lattice {
  std::vector<int> xs, ys;
  std::vector<SurfaceSample> hits;
  std::vector<glm::vec3> values;
  std::vector<SampleCounts> costs;

  std::size_t index(std::size_t a, std::size_t b) const { return b * xs.size() + a; }
};

Lattice evaluate_lattice(const CoherenceInput& in, scene::Progress& progress) {
  Lattice l;
  l.xs = lattice_coordinates(in.width, in.block, in.antialias);
  l.ys = lattice_coordinates(in.height, in.block, in.antialias);
  const std::size_t count = l.xs.size() * l.ys.size();
  l.hits.resize(count);
  l.values.assign(count, glm::vec3(0.0f));
  l.costs.resize(count);
  progress.begin("lattice", count);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 16), [&](const tbb::blocked_range<std::size_t>& r) {
    if (progress.cancelled()) return;
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      std::size_t a = k % l.xs.size(), b = k / l.xs.size();
      l.hits[k] = in.surface(subsample_position(l.xs[a], l.ys[b], in.antialias));
      if (l.hits[k].hit.shaded()) l.values[k] = in.shade(l.hits[k], l.costs[k]);
    }
    progress.advance(r.size());
  });
  progress.end();
  return l;
}

// The four corners within `spread` Delta E of each other on the display (CIELAB through the exposure).
bool corners_agree(const glm::vec3 (&c)[4], float exposure, float spread) {
  Lab lab[4];
  for (int i = 0; i < 4; ++i) lab[i] = to_lab(exposure * c[i]);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (delta_e(lab[i], lab[j]) > spread) return false;
  return true;
}

// Bilinear interpolation of the corners (0: x0 y0, 1: x1 y0, 2: x0 y1, 3: x1 y1).
glm::vec3 bilinear(const glm::vec3 (&c)[4], float tx, float ty) {
  return (1.0f - ty) * ((1.0f - tx) * c[0] + tx * c[1]) + ty * ((1.0f - tx) * c[2] + tx * c[3]);
}

float fraction(int i, int i0, int i1) { return i1 > i0 ? static_cast<float>(i - i0) / static_cast<float>(i1 - i0) : 0.0f; }

// What one block did.
struct BlockResult {
  bool coherent = false;
  int exact = 0;  // subsamples evaluated besides the lattice points
};

// One block of pixels: interpolated from the lattice if coherent, else evaluated subsample by subsample.
// Writes only the block's own pixels and costs.
BlockResult render_block(const CoherenceInput& in, const Lattice& l, std::size_t bx, std::size_t by, Image& image,
                  std::vector<SampleCounts>& costs) {
  const int n = in.antialias;
  const int x0 = l.xs[bx], x1 = l.xs[bx + 1], y0 = l.ys[by], y1 = l.ys[by + 1];
  const std::size_t corner[4] = {l.index(bx, by), l.index(bx + 1, by), l.index(bx, by + 1), l.index(bx + 1, by + 1)};
  const glm::vec3 value[4] = {l.values[corner[0]], l.values[corner[1]], l.values[corner[2]], l.values[corner[3]]};
  bool coherent = in.jnd > 0.0f && corners_agree(value, in.exposure, kCornerSpread * in.jnd);
  for (int k = 1; k < 4 && coherent; ++k) coherent = same_surface(l.hits[corner[0]], l.hits[corner[k]]);
  // The block's own subsamples: pixels [px0, px1) x [py0, py1).
  const int px0 = static_cast<int>(bx) * in.block, px1 = std::min(in.width, px0 + in.block);
  const int py0 = static_cast<int>(by) * in.block, py1 = std::min(in.height, py0 + in.block);
  const int sx0 = px0 * n, sw = (px1 - px0) * n, sy0 = py0 * n, sh = (py1 - py0) * n;
  std::vector<SurfaceSample> hits(static_cast<std::size_t>(sw) * sh);
  for (int j = 0; j < sh; ++j)
    for (int i = 0; i < sw; ++i) {
      SurfaceSample& s = hits[static_cast<std::size_t>(j) * sw + i];
      s = in.surface(subsample_position(sx0 + i, sy0 + j, n));
      coherent = coherent && same_surface(l.hits[corner[0]], s);
    }
  BlockResult result{false, 0};
  // The centre subsample is evaluated and must match the corners' bilinear fit within the JND: a gradient passes,
  // a highlight or shadow that no corner sees does not.
  const int ci = (x0 + x1) / 2, cj = (y0 + y1) / 2;
  const bool has_centre = ci > x0 && ci < x1 && cj > y0 && cj < y1;
  glm::vec3 centre(0.0f);
  const bool centre_done = coherent && has_centre;
  if (centre_done) {
    const SurfaceSample& s = hits[static_cast<std::size_t>(cj - sy0) * sw + (ci - sx0)];
    if (s.hit.shaded()) centre = in.shade(s, costs[static_cast<std::size_t>(cj / n) * in.width + ci / n]);
    ++result.exact;
    glm::vec3 fit = bilinear(value, fraction(ci, x0, x1), fraction(cj, y0, y1));
    coherent = delta_e(to_lab(in.exposure * centre), to_lab(in.exposure * fit)) <= in.jnd;
  }
  result.coherent = coherent;
  for (int py = py0; py < py1; ++py)
    for (int px = px0; px < px1; ++px) image.at(px, py) = glm::vec3(0.0f);
  for (int j = 0; j < sh; ++j)
    for (int i = 0; i < sw; ++i) {
      const int si = sx0 + i, sj = sy0 + j;
      const int px = si / n, py = sj / n;
      const bool on_x = si == x0 || si == x1, on_y = sj == y0 || sj == y1;
      glm::vec3 v(0.0f);
      if (on_x && on_y) {
        v = l.values[l.index(si == x0 ? bx : bx + 1, sj == y0 ? by : by + 1)];
      } else if (centre_done && si == ci && sj == cj) {
        v = centre;  // evaluated above
      } else if (coherent) {
        v = bilinear(value, fraction(si, x0, x1), fraction(sj, y0, y1));
      } else {
        const SurfaceSample& s = hits[static_cast<std::size_t>(j) * sw + i];
        if (s.hit.shaded()) v = in.shade(s, costs[static_cast<std::size_t>(py) * in.width + px]);
        ++result.exact;
      }
      image.at(px, py) += v;
    }
  const float inv = 1.0f / static_cast<float>(n * n);
  for (int py = py0; py < py1; ++py)
    for (int px = px0; px < px1; ++px) image.at(px, py) *= inv;
  return result;
}

}  // namespace

glm::vec2 subsample_position(int i, int j, int antialias) {
  float n = static_cast<float>(std::max(1, antialias));
  return {(static_cast<float>(i) + 0.5f) / n, (static_cast<float>(j) + 0.5f) / n};
}

CoherenceReport render_coherent(const CoherenceInput& in, Image& image, std::vector<SampleCounts>& costs,
                                scene::Progress& progress) {
  CoherenceReport report;
  if (in.width <= 0 || in.height <= 0) return report;
  CoherenceInput input = in;
  input.block = std::max(1, in.block);
  input.antialias = std::max(1, in.antialias);
  Lattice l = evaluate_lattice(input, progress);
  if (progress.cancelled()) return report;
  const std::size_t bw = l.xs.size() - 1, bh = l.ys.size() - 1, blocks = bw * bh;
  std::vector<BlockResult> done(blocks);
  progress.begin("gather", blocks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t b = r.begin(); b != r.end(); ++b) {
      if (progress.cancelled()) return;
      done[b] = render_block(input, l, b % bw, b / bw, image, costs);
      progress.advance(1);
    }
  });
  progress.end();
  // Lattice costs go to the pixel each point lies in, once per distinct point, in a fixed order.
  const int n = input.antialias;
  double lattice_points = 0.0;
  for (std::size_t b = 0; b < l.ys.size(); ++b) {
    if (b > 0 && l.ys[b] == l.ys[b - 1]) continue;
    for (std::size_t a = 0; a < l.xs.size(); ++a) {
      if (a > 0 && l.xs[a] == l.xs[a - 1]) continue;
      SampleCounts& c = costs[static_cast<std::size_t>(l.ys[b] / n) * input.width + l.xs[a] / n];
      const SampleCounts& add = l.costs[l.index(a, b)];
      lattice_points += 1.0;
      c.visibility += add.visibility;
      c.form_factor += add.form_factor;
    }
  }
  report.subsamples = static_cast<double>(input.width) * input.height * n * n;
  report.blocks = static_cast<double>(blocks);
  report.evaluated = lattice_points;
  for (const BlockResult& r : done) report.coherent_blocks += r.coherent ? 1 : 0, report.evaluated += r.exact;
  return report;
}

}  // namespace thrifty::gather
