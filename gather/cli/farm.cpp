#include "gather/cli/farm.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "gather/cli/atomic_file.h"
#include "gather/cli/commands.h"
#include "gather/cli/json_text.h"
#include "gather/cli/output_names.h"
#include "gather/cli/render_report.h"
#include "gather/cli/scene_setup.h"
#include "gather/cli/solution_store.h"
#include "gather/cli/tile_part.h"

namespace thrifty::cli {
namespace {

JobResult finished(int status, double seconds = 0.0) {
  JobResult r;
  r.status = status;
  r.seconds = seconds;
  return r;
}

std::string tile_name(int index, int count) { return "tile " + std::to_string(index) + " of " + std::to_string(count); }

// Why `part` (from file `name`) does not belong with the first part, or "".
std::string mismatch(const TilePart& first, const std::string& first_name, const TilePart& part,
                     const std::string& name) {
  const PartIdentity &a = first.identity, &b = part.identity;
  if (a.scene_hash != b.scene_hash)
    return name + " was rendered from another scene than " + first_name +
           " (its geometry, materials, radiosity settings or seed differ)";
  if (a.count != b.count)
    return name + " is " + tile_name(part.index, b.count) + ", " + first_name + " " + tile_name(first.index, a.count) +
           ": the parts come from different splits";
  if (!(a == b))
    return name + " was rendered with other settings than " + first_name + " (image, gather or camera)";
  return "";
}

// The tiles of the split that no part holds, in a sentence, or "".
std::string missing_tiles(const std::map<int, std::string>& have, int count) {
  std::string list, options;
  int missing = 0;
  for (int i = 0; i < count; ++i) {
    if (have.count(i)) continue;
    if (++missing <= 20) {
      list += (list.empty() ? "" : ", ") + std::to_string(i);
      options += (options.empty() ? "" : " ") + ("--tile " + std::to_string(i) + "/" + std::to_string(count));
    }
  }
  if (missing == 0) return "";
  std::string more = missing > 20 ? " and " + std::to_string(missing - 20) + " more" : "";
  return (missing == 1 ? "tile " : "tiles ") + list + more + " of " + std::to_string(count) + (missing == 1 ? " is" : " are") +
         " missing; render " + (missing == 1 ? "it" : "them") + " with " + options;
}

// Reads and checks every part; returns the error (exit status 2) or "".
std::string read_parts(const MergeOptions& options, std::vector<TilePart>& parts) {
  std::map<int, std::string> have;
  for (const std::string& name : options.parts) {
    std::string error;
    std::optional<std::vector<std::uint8_t>> bytes = read_file_bytes(name, error);
    if (!bytes) return error;
    std::optional<TilePart> part = decode_part(*bytes, error);
    if (!part) return name + " " + error;
    if (!parts.empty())
      if (std::string why = mismatch(parts.front(), options.parts.front(), *part, name); !why.empty()) return why;
    if (auto [at, fresh] = have.emplace(part->index, name); !fresh)
      return tile_name(part->index, part->identity.count) + " is given twice: " + at->second + " and " + name;
    parts.push_back(std::move(*part));
  }
  return missing_tiles(have, parts.front().identity.count);
}

// The merged image's statistics: the split, the tiles' seconds, the sample means as render reduces them.
scene::Statistics merge_figures(const std::vector<TilePart>& parts, const gather::StitchedImage& whole) {
  const PartIdentity& id = parts.front().identity;
  scene::Statistics stats;
  stats.set("image.width", id.width);
  stats.set("image.height", id.height);
  stats.set("merge.tiles", id.count);
  double sum = 0.0, longest = 0.0;
  for (const TilePart& p : parts) sum += p.seconds, longest = std::max(longest, p.seconds);
  stats.set("time.tiles.sum", sum);
  stats.set("time.tiles.longest", longest);
  double vis = 0.0, ff = 0.0;
  for (const gather::SampleCounts& c : whole.counts) vis += c.visibility, ff += c.form_factor;
  const double points = static_cast<double>(id.width) * id.height * id.antialias * id.antialias;
  stats.set("samples.visibility_per_point", whole.counts.empty() ? 0.0 : vis / points);
  stats.set("samples.form_factor_per_point", whole.counts.empty() ? 0.0 : ff / points);
  return stats;
}

}  // namespace

JobResult render_farm_tile(const RenderJob& job, const gather::RenderRequest& request, const RenderOptions& options,
                           const scene::Stopwatch& clock, ConsoleProgress& progress) {
  gather::TiledRender render(request, progress);
  if (!render.error().empty()) return print_error("cannot render: " + render.error()), finished(kExitInternal);
  const int index = options.tile_index, count = options.tile_count;
  TilePart part;
  const scene::Camera& camera = request.camera ? *request.camera : *request.scene->camera;
  part.identity = part_identity(*request.geometry, request.settings, camera, count);
  part.index = index;
  const gather::PixelRect rect = farm_tile(index, count, render.width(), render.height());
  part.pixels = render.render(rect, progress);
  if (progress.cancelled()) return finished(kExitInterrupted);
  part.seconds = clock.seconds();
  const std::string path = part_path_for(job.paths.image, index, count);
  const std::vector<std::uint8_t> bytes = encode_part(part);
  auto write = [&](const std::string& temporary) -> std::optional<std::string> {
    std::FILE* f = std::fopen(temporary.c_str(), "wb");
    bool ok = f && std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    if (f && std::fclose(f) != 0) ok = false;
    if (!ok) return "cannot write " + path;
    return std::nullopt;
  };
  if (auto e = write_atomically(path, write)) return print_error(*e), finished(kExitInternal);
  if (!options.quiet)
    progress.message("thrifty: wrote " + path + " (" + tile_name(index, count) + ": rows " + std::to_string(rect.y0) +
                     " to " + std::to_string(rect.y1 - 1) + " of " + std::to_string(render.height()) + ", " +
                     part.identity.method + ") in " + format("%.2f", part.seconds) + " s\n");
  return finished(kExitOk, part.seconds);
}

int run_merge(const MergeOptions& options) {
  if (auto bad = check_output_path(options.output, true)) return print_error(*bad), kExitBadInput;
  std::vector<TilePart> parts;
  if (std::string error = read_parts(options, parts); !error.empty()) return print_error(error), kExitBadInput;
  const PartIdentity& id = parts.front().identity;
  std::vector<gather::TilePixels> tiles;
  for (TilePart& p : parts) tiles.push_back(std::move(p.pixels));
  gather::StitchedImage whole = gather::stitch(tiles, id.width, id.height);
  OutputPaths paths = output_paths_for(options.output);
  StagedFiles files;
  if (auto e = files.add_image(paths.image, whole.image, id.exposure)) return print_error(*e), kExitInternal;
  if (auto e = files.add_text(paths.stats, statistics_json(merge_figures(parts, whole)))) return print_error(*e), kExitInternal;
  if (auto e = files.commit()) return print_error(*e), kExitInternal;
  std::fprintf(stderr, "thrifty: merged %d tiles into %s (%d x %d, %s); figures in %s\n", id.count,
               paths.image.c_str(), id.width, id.height, id.method.c_str(), paths.stats.c_str());
  return kExitOk;
}

}  // namespace thrifty::cli
