#pragma once
/// Diagnostic images drawn beside the render: the per-pixel sample counts (paper Fig. 1 right, Fig. 6) and the
/// leaf mesh drawn as a wireframe over the radiosity image (paper Fig. 4 b, c).
#include <vector>

#include <glm/vec3.hpp>

#include "gather/final_gather/costs.h"
#include "gather/image/image.h"
#include "gather/screen/camera.h"
#include "gather/screen/leaf_mesh_view.h"

namespace thrifty::gather {

/// Red: visibility samples, green: form-factor samples, per shading point, divided by `samples_N`; from
/// `per_pixel` (row-major, width * height, each the sum over `points_per_pixel` shading points).
Image sample_count_image(const std::vector<SampleCounts>& per_pixel, int width, int height, int points_per_pixel,
                         int samples_N);

/// Distance along each pixel's centre ray to the nearest leaf-mesh hit, +inf for a miss; row-major. Parallel.
std::vector<float> leaf_depth_buffer(const LeafMeshView& view, const Camera& camera, int width, int height);

/// A copy of `base` with every leaf-mesh edge drawn as a one-pixel line where the depth buffer shows it visible
/// (within a relative tolerance). Lines are black over pixels whose display value (exposure * luminance) exceeds
/// 0.5 and display white (1 / exposure) over darker ones, so they stand out at the image's exposure.
/// Serial; deterministic.
Image draw_leaf_mesh(const Image& base, const LeafMeshView& view, const Camera& camera,
                     const std::vector<float>& depth, float exposure = 1.0f);

}  // namespace thrifty::gather
