#pragma once
/// `mpirun -n K thrifty render ...` over gather/cli/cluster.h: what rank 0 does inside a render (tell the ranks,
/// broadcast the solution, render tiles everywhere, put their figures in the statistics), and the loop of the
/// other ranks. A worker reads the scene itself (the same command line, on a shared file system) for the input
/// geometry its rays need, but never solves: the solution comes from rank 0 as solution-file bytes.
#include <optional>
#include <string>
#include <vector>

#include "gather/cli/options.h"
#include "gather/cli/render_job.h"
#include "gather/render.h"
#include "gather/tiled_render.h"

namespace thrifty::cli {

/// The tiles of an mpirun render: squares of `size` pixels (narrower at the right and bottom edges), handed out
/// largest first (full tiles in row order, then the edge tiles), so that no large tile starts last.
std::vector<gather::PixelRect> tile_queue(int width, int height, int size);

/// Rank 0, before the radiosity step of `job`: tells the other ranks which render follows.
void announce_job(const RenderJob& job);

/// Rank 0, after the radiosity step: broadcasts `solution` (null for method path, or after a Ctrl-C: then the
/// ranks skip the render), with its `key`; adds "mpi.broadcast_bytes", "time.mpi.encode", "time.mpi.broadcast".
void broadcast_solution(const solver::Solution* solution, const solver::SolutionKey& key, bool cancelled,
                        scene::Statistics& stats);

/// Rank 0: the gather of `request` by every rank; the per-rank figures go to `stats` ("mpi.*"). `status` gets a
/// failing rank's exit status (its message printed) or kExitOk.
gather::RenderOutput render_on_every_rank(const gather::RenderRequest& request, int tile_size,
                                          scene::Statistics& stats, ConsoleProgress& progress, int& status);

/// Rank 0, once the command is over: tells the other ranks to stop with `status`.
void stop_every_rank(int status);

/// A rank other than 0: serves renders until rank 0 says stop; returns the job's exit status.
int serve_renders(const RenderOptions& options);

}  // namespace thrifty::cli
