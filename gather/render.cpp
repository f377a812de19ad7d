#include "gather/render.h"

#include <vector>

#include "gather/final_gather/final_gather.h"
#include "gather/tiled_render.h"

namespace thrifty::gather {

RenderReuse::RenderReuse() : lists_(std::make_unique<SenderListCache>()) {}
RenderReuse::~RenderReuse() = default;
RenderReuse::RenderReuse(RenderReuse&&) noexcept = default;
RenderReuse& RenderReuse::operator=(RenderReuse&&) noexcept = default;
void RenderReuse::clear() { lists_->clear(); }
SenderListCache& RenderReuse::lists() { return *lists_; }

// One tile, the whole image: the same pixels as any split of it (gather/tiled_render.h).
RenderOutput render(const RenderRequest& request, scene::Progress& progress) {
  TiledRender tiles(request, progress);
  if (!tiles.error().empty()) return tiles.assemble({}, {}, progress);
  std::vector<TilePixels> whole;
  whole.push_back(tiles.render(PixelRect{0, 0, tiles.width(), tiles.height()}, progress));
  return tiles.assemble(whole, tiles.point_times(), progress);
}

void add_to_statistics(const RenderFigures& f, scene::Statistics& stats) {
  stats.set("image.width", f.width);
  stats.set("image.height", f.height);
  if (f.error) {
    stats.set("gather.error", 1.0);
    return;
  }
  if (f.path) {
    stats.set("path.samples", f.path->samples);
    stats.set("path.samples_per_pixel", f.path->samples_per_pixel);
    stats.set("path.emitters", f.path->emitters);
  }
  if (f.gather) {
    stats.set("time.gather.visible", f.gather->visible_seconds);
    add_to_statistics(f.gather->preparation, stats);
    if (f.gather->coherent) {
      stats.set("gather.coherence_blocks", f.gather->coherence_blocks);
      stats.set("gather.coherence_coherent_blocks", f.gather->coherence_coherent_blocks);
      stats.set("gather.coherence_evaluated_fraction", f.gather->coherence_evaluated_fraction);
    }
    add_to_statistics(f.gather->points, stats);
    stats.set("gather.avg_vis_samples", f.gather->vis_per_pixel);
    stats.set("gather.avg_ff_samples", f.gather->ff_per_pixel);
  }
  stats.set("gather.primary_rays", f.primary_rays);
  stats.set("time.gather.total", f.seconds);
}

RenderOutput render(const RenderRequest& request, scene::Statistics& stats, scene::Progress& progress) {
  RenderOutput out = render(request, progress);
  add_to_statistics(out.figures, stats);
  return out;
}

}  // namespace thrifty::gather
