#include "gather/cli/mpi_render.h"

#include <algorithm>
#include <cstdlib>

#include <tbb/global_control.h>

#include "gather/cli/cluster.h"
#include "gather/cli/commands.h"
#include "gather/cli/scene_setup.h"
#include "lang/parse.h"
#include "solver/solution_file.h"

namespace thrifty::cli {
namespace {

// The first byte of the solution broadcast: what follows.
enum SolutionMark : std::uint8_t { kSkip = 0, kNoSolution = 1, kSolution = 2 };

// What a worker needs for one render, read from the scene as rank 0 read it.
struct WorkerJob {
  std::optional<lang::ParseResult> parsed;
  scene::Settings settings;
  const scene::Camera* camera = nullptr;
  std::optional<solver::InputGeometry> geometry;
  std::string error;  // empty: ready
};

void prepare_worker_job(const RenderOptions& options, const cluster::Ticket& ticket, WorkerJob& w) {
  lang::ParseOptions parse{options.include_dirs, options.defines, nullptr, ticket.clock};
  w.parsed = lang::parse_file(options.scene_file, parse);
  if (!w.parsed->ok()) return (w.error = "the scene has errors here:\n" + w.parsed->diagnostics.format_all()), void();
  const scene::Scene& scene = w.parsed->scene;
  const scene::Variant* variant = ticket.variant ? scene.find_variant(*ticket.variant) : nullptr;
  if (ticket.variant && !variant) return (w.error = "the scene has no variant '" + *ticket.variant + "' here"), void();
  std::optional<scene::Settings> settings = settings_in_force(scene, variant, options, w.error);
  if (!settings) return;
  w.settings = *settings;
  if (ticket.camera) {
    std::optional<std::vector<const scene::Camera*>> cameras = select_cameras(scene, *ticket.camera, w.error);
    if (!cameras) return;
    w.camera = cameras->front();
  }
  scene::Diagnostics diagnostics;
  w.geometry.emplace(solver::build_input_geometry(scene, diagnostics));
  if (diagnostics.has_errors()) w.error = "the input geometry has errors here:\n" + diagnostics.format_all();
}

// Decodes rank 0's solution and checks it against this rank's own reading of the scene.
std::optional<solver::Solution> received_solution(const std::vector<std::uint8_t>& bytes, const WorkerJob& w,
                                                  std::string& error) {
  solver::DecodedSolution decoded = solver::decode_solution(std::span(bytes).subspan(1));
  if (!decoded.ok()) return (error = "the solution from rank 0 " + decoded.error), std::nullopt;
  solver::SolutionKey mine = solver::solution_key(*w.geometry, w.settings.radiosity, w.settings.seed);
  if (decoded.key != mine)
    return (error = "rank 0 solved other " + solver::differing_parts(decoded.key, mine) + " than this rank reads"),
           std::nullopt;
  return std::move(decoded.solution);
}

// The final gather's preparation shared by the ranks (PreparationExchange, gather/final_gather/costs.h), over MPI.
class RankExchange final : public gather::PreparationExchange {
 public:
  int part() const override { return cluster::rank(); }
  int parts() const override { return cluster::size(); }
  std::vector<std::vector<std::uint8_t>> all_gather(std::vector<std::uint8_t> mine) override {
    double seconds = 0.0;
    return cluster::all_gather_bytes(std::move(mine), seconds);
  }
};

// One render on a worker: prepare, receive the solution, then serve tiles (or report why not). The ranks prepare
// the final gather together, so they first agree that every one of them can.
void serve_one(const RenderOptions& options, const cluster::Ticket& ticket) {
  scene::Stopwatch clock;
  WorkerJob w;
  prepare_worker_job(options, ticket, w);
  // The tests' way to make one rank fail where rank 0 does not (tests/unit/cli/mpi_cli_test.cpp).
  if (const char* failing = std::getenv("THRIFTY_TEST_FAIL_RANK"); failing && std::atoi(failing) == cluster::rank())
    w.error = "failing on request (THRIFTY_TEST_FAIL_RANK)";
  double seconds = 0.0;
  std::vector<std::uint8_t> bytes = cluster::broadcast_bytes({}, seconds);
  if (bytes.empty() || bytes[0] == kSkip) return;
  std::optional<solver::Solution> solution;
  if (w.error.empty() && bytes[0] == kSolution) solution = received_solution(bytes, w, w.error);
  bytes = {};
  std::optional<tbb::global_control> threads;
  if (w.error.empty() && w.settings.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(w.settings.threads));
  if (!cluster::all_ready(w.error.empty()))
    return cluster::serve_tiles(nullptr, {}, w.error.empty() ? kExitOk : kExitBadInput, w.error, clock.seconds());
  std::vector<gather::PixelRect> queue;
  std::optional<gather::TiledRender> render;
  RankExchange exchange;
  if (w.error.empty()) {
    gather::RenderRequest request{&w.parsed->scene, w.settings, &*w.geometry, solution ? &*solution : nullptr,
                                  false, w.camera};
    request.exchange = &exchange;
    render.emplace(request, scene::silent_progress());
    if (!render->error().empty()) w.error = "cannot render: " + render->error();
    queue = tile_queue(render->width(), render->height(), options.tile_size);
  }
  if (!w.error.empty()) return cluster::serve_tiles(nullptr, {}, kExitBadInput, w.error, clock.seconds());
  cluster::serve_tiles(&*render, queue, kExitOk, "", clock.seconds());
}

}  // namespace

std::vector<gather::PixelRect> tile_queue(int width, int height, int size) {
  size = std::max(1, size);
  std::vector<gather::PixelRect> tiles;
  for (int y = 0; y < height; y += size)
    for (int x = 0; x < width; x += size) tiles.push_back({x, y, std::min(x + size, width), std::min(y + size, height)});
  std::stable_sort(tiles.begin(), tiles.end(),
                   [](const gather::PixelRect& a, const gather::PixelRect& b) { return a.area() > b.area(); });
  return tiles;
}

void announce_job(const RenderJob& job) {
  cluster::Ticket ticket;
  ticket.clock = job.clock;
  if (job.variant) ticket.variant = job.variant->name;
  if (job.camera) ticket.camera = job.camera->name;
  cluster::broadcast_ticket(ticket);
}

void broadcast_solution(const solver::Solution* solution, const solver::SolutionKey& key, bool cancelled,
                        scene::Statistics& stats) {
  scene::Stopwatch encode_clock;
  std::vector<std::uint8_t> bytes{cancelled ? kSkip : solution ? kSolution : kNoSolution};
  if (!cancelled && solution) {
    std::vector<std::uint8_t> file = solver::encode_solution(*solution, key);
    bytes.insert(bytes.end(), file.begin(), file.end());
  }
  stats.set("time.mpi.encode", encode_clock.seconds());
  double seconds = 0.0;
  const double size = static_cast<double>(bytes.size());
  cluster::broadcast_bytes(std::move(bytes), seconds);
  stats.set("mpi.broadcast_bytes", size);
  stats.set("time.mpi.broadcast", seconds);
}

gather::RenderOutput render_on_every_rank(const gather::RenderRequest& request, int tile_size,
                                          scene::Statistics& stats, ConsoleProgress& progress, int& status) {
  // Every rank prepares a share of the final gather, so each must have come this far: else only their reports.
  if (!cluster::all_ready(true)) {
    cluster::Harvest harvest = cluster::render_tiles_everywhere(nullptr, {}, 0.0, progress);
    status = harvest.status != kExitOk ? harvest.status : kExitInternal;
    print_error(harvest.error.empty() ? "a rank could not prepare the render" : harvest.error);
    return gather::RenderOutput{};
  }
  // One progress line for the job: "gather", with the preparation and the tiles of every rank inside it.
  progress.begin("gather", 0);
  scene::Stopwatch clock;
  RankExchange exchange;
  gather::RenderRequest shared = request;
  shared.exchange = &exchange;
  gather::TiledRender render(shared, progress);
  std::vector<gather::PixelRect> queue = tile_queue(render.width(), render.height(), tile_size);
  const double prepare_seconds = clock.seconds();
  progress.begin("tiles", queue.size());
  cluster::Harvest harvest = cluster::render_tiles_everywhere(&render, queue, prepare_seconds, progress);
  progress.end();
  progress.end();
  status = harvest.status;
  if (status != kExitOk) print_error(harvest.error);
  stats.set("mpi.ranks", static_cast<double>(harvest.ranks.size()));
  stats.set("mpi.tile_size", tile_size);
  stats.set("mpi.tiles", static_cast<double>(queue.size()));
  for (std::size_t r = 0; r < harvest.ranks.size(); ++r) {
    const std::string key = "mpi.rank" + std::to_string(r);
    stats.set(key + ".tiles", harvest.ranks[r].tiles);
    stats.set("time." + key + ".busy", harvest.ranks[r].busy_seconds);
    stats.set("time." + key + ".prepare", harvest.ranks[r].prepare_seconds);
  }
  if (status != kExitOk || harvest.cancelled) return gather::RenderOutput{};
  gather::RenderOutput out = render.assemble(harvest.tiles, harvest.points, progress);
  // The shared preparation (gather/final_gather/preparation_split.h): each rank's share and the exchange.
  if (out.figures.gather && !out.figures.gather->preparation.parts.empty()) {
    const gather::PreparationFigures& f = out.figures.gather->preparation;
    stats.set("mpi.exchange_bytes", f.exchange_bytes);
    stats.set("time.mpi.exchange", f.exchange_seconds);
    for (std::size_t r = 0; r < f.parts.size(); ++r) {
      const std::string key = "mpi.rank" + std::to_string(r);
      const gather::PartFigures& p = f.parts[r];
      stats.set(key + ".vertices_listed", p.vertices_listed);
      stats.set(key + ".vertices_prepared", p.vertices_prepared);
      stats.set(key + ".vertices_classified", p.vertices_classified);
      stats.set(key + ".leaf_links", p.leaf_links);
      stats.set(key + ".exchange_bytes", p.exchange_bytes);
      stats.set("time." + key + ".share", p.seconds);
      stats.set("time." + key + ".exchange", p.exchange_seconds);
    }
  }
  return out;
}

void stop_every_rank(int status) {
  cluster::Ticket ticket;
  ticket.stop = true;
  ticket.status = status;
  cluster::broadcast_ticket(ticket);
}

int serve_renders(const RenderOptions& options) {
  for (;;) {
    cluster::Ticket ticket = cluster::broadcast_ticket({});
    if (ticket.stop) return ticket.status;
    serve_one(options, ticket);
  }
}

}  // namespace thrifty::cli
