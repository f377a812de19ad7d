#pragma once
/// Farm mode: `thrifty render --tile I/N` renders one band of rows into a part file (gather/cli/tile_part.h);
/// `thrifty merge` (commands.h) stitches the parts.
#include "gather/cli/render_job.h"
#include "gather/render.h"

namespace thrifty::cli {

/// The job's tile options.tile_index of options.tile_count, written atomically to its part file
/// (part_path_for(job.paths.image, ...)). `clock` times the job from its radiosity step.
JobResult render_farm_tile(const RenderJob& job, const gather::RenderRequest& request, const RenderOptions& options,
                           const scene::Stopwatch& clock, ConsoleProgress& progress);

}  // namespace thrifty::cli
