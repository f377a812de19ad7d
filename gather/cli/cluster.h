#pragma once
/// The ranks of an `mpirun` job, as `thrifty render` uses them: rank 0 runs the command as one process would
/// (parse, solve or load, write), tells the other ranks which render comes next (a ticket), broadcasts the solution
/// file's bytes, and hands out image tiles from a queue; the other ranks serve tiles until told to stop. This
/// header names no MPI type: MPI itself is used only in gather/cli/mpi_transport.cpp (built when CMake finds
/// MPI and THRIFTY_MPI is on; gather/cli/mpi_absent.cpp otherwise, where start() always says "one process").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gather/tiled_render.h"
#include "lang/scene/progress.h"

namespace thrifty::cli::cluster {

/// Starts MPI if this process was launched by mpirun (Open MPI, MPICH or Slurm's PMI set the environment) and
/// returns the number of ranks; 1 without mpirun or without MPI support (then nothing else here may be called).
int start();
/// This process's rank (0 without MPI).
int rank();
/// The number of ranks start() found (1 before it, without mpirun, or without MPI).
int size();
/// Ends MPI (after start() returned more than 1).
void finish();
/// Stops every rank at once with `status` (a rank that cannot go on alone).
[[noreturn]] void abort_all(int status);

/// What rank 0 tells the other ranks before each render: which render it is, or stop with an exit status.
struct Ticket {
  bool stop = false;
  int status = 0;                     ///< with stop: the exit status of the job
  std::optional<double> clock;        ///< the frame's clock (--frames)
  std::optional<std::string> variant; ///< the variant's name; unset: the base settings
  std::optional<std::string> camera;  ///< the named camera; unset: the default camera
};

/// Rank 0: sends `ticket` to every other rank. The others: receives it.
Ticket broadcast_ticket(const Ticket& ticket);

/// Rank 0: sends `bytes` to every other rank; the others: receive them. `seconds` gets the broadcast's wall time.
std::vector<std::uint8_t> broadcast_bytes(std::vector<std::uint8_t> bytes, double& seconds);

/// Every rank: true if every rank says `ready` (before a step that needs them all, such as the shared
/// preparation of the final gather).
bool all_ready(bool ready);

/// Every rank: every rank's `bytes`, rank 0 first (the shared preparation's exchange). `seconds` gets its wall time.
std::vector<std::vector<std::uint8_t>> all_gather_bytes(std::vector<std::uint8_t> bytes, double& seconds);

/// What one rank did in the tile phase.
struct RankFigures {
  int tiles = 0;                 ///< tiles it rendered
  double busy_seconds = 0.0;     ///< wall seconds rendering them
  double prepare_seconds = 0.0;  ///< its preparation (parse, geometry, decode, visible pass, final gather set-up)
};

/// Rank 0's harvest of the tile phase.
struct Harvest {
  std::vector<gather::TilePixels> tiles;   ///< in queue order; complete only if status == 0 and not cancelled
  gather::PointTimes points;               ///< summed over the ranks
  std::vector<RankFigures> ranks;          ///< per rank, rank 0 first
  int status = 0;                          ///< a failing rank's exit status
  std::string error;                       ///< its message ("rank 3: ...")
  bool cancelled = false;
};

/// Rank 0: renders `queue` (tiles in the order they are handed out) with every rank, itself included, and
/// collects them. `prepare_seconds`: rank 0's own preparation. Reports one progress unit per tile. With `render`
/// null (some rank could not prepare) and an empty queue: only collects the ranks' reports.
Harvest render_tiles_everywhere(const gather::TiledRender* render, const std::vector<gather::PixelRect>& queue,
                                double prepare_seconds, scene::Progress& progress);

/// The other ranks: asks rank 0 for tiles and renders them with `render` until told to stop. With `render` null
/// (this rank or another could not prepare), reports `status` (0: this rank could) and `error` and renders
/// nothing.
void serve_tiles(const gather::TiledRender* render, const std::vector<gather::PixelRect>& queue, int status,
                 const std::string& error, double prepare_seconds);

}  // namespace thrifty::cli::cluster
