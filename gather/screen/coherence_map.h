#pragma once
/// Image-space coherence for the final gather (after Guo's directional coherence maps, 1998, which the paper used
/// for its 36x oversampled images; the oriented interpolation along edges is left out). The n x n subsamples of
/// every pixel sit on a regular grid (stratum centres). The gather is evaluated exactly on a lattice every
/// `block` pixels; inside a block of block x block pixels the subsamples are interpolated bilinearly from the four
/// lattice corners where the block is coherent (every primary hit on one plane, the corners within 4 JNDs of
/// each other, and the block's centre, evaluated, within 1 JND of the corners' bilinear fit), and evaluated
/// exactly where it is not. Deterministic whatever the thread count: each block writes
/// only its own pixels and reads only the lattice.
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gather/final_gather/costs.h"
#include "gather/image/image.h"
#include "gather/screen/leaf_mesh_view.h"
#include "lang/scene/progress.h"

namespace thrifty::gather {

/// A primary hit with the front normal of its leaf, for the coherence test.
struct SurfaceSample {
  LeafHit hit;
  glm::vec3 normal{0.0f};
};

/// What the coherent pass needs of the renderer. Both callbacks are called concurrently from several threads.
struct CoherenceInput {
  int width = 0, height = 0;    ///< image size in pixels
  int antialias = 1;            ///< n: n x n subsamples per pixel
  int block = 4;                ///< block edge in pixels (>= 1)
  float jnd = 1.0f;             ///< CIELAB Delta E of the centre test (corners: 4 x; 0: never interpolate)
  float exposure = 1.0f;        ///< display value = exposure x radiance, for the colour test
  std::function<SurfaceSample(glm::vec2 pixel_position)> surface;                  ///< the primary hit there
  std::function<glm::vec3(const SurfaceSample&, SampleCounts& cost)> shade;       ///< its exact radiance
};

/// How much the pass interpolated.
struct CoherenceReport {
  double subsamples = 0;     ///< n^2 x pixels
  double evaluated = 0;      ///< of them, evaluated exactly (lattice points included)
  double blocks = 0;
  double coherent_blocks = 0;
};

/// The continuous pixel position of subsample (i, j) of the subsample grid (width n x height n): stratum centres.
glm::vec2 subsample_position(int i, int j, int antialias);

/// Fills `image` (pixel = mean of its subsamples) and `costs` (per pixel, the samples spent on its exactly
/// evaluated subsamples) for `in`. Reports one progress unit per block row; stops early if cancelled.
CoherenceReport render_coherent(const CoherenceInput& in, Image& image, std::vector<SampleCounts>& costs,
                                scene::Progress& progress);

}  // namespace thrifty::gather
