#include "gather/cli/comparison_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "gather/cli/atomic_file.h"
#include "gather/cli/json_text.h"
#include "gather/cli/output_names.h"
#include "gather/cli/render_report.h"

namespace thrifty::cli {
namespace {

nlohmann::ordered_json entry_json(const SheetEntry& e) {
  using D = gather::ImageDifference;
  auto difference = [&e](double D::*member) { return e.difference ? json_figure((*e.difference).*member, 6) : nullptr; };
  return {{"name", e.name},
          {"image", e.image},
          {"seconds", json_figure(e.seconds, 6)},
          {"avg_vis_samples", json_figure(e.visibility_per_point, 6)},
          {"avg_ff_samples", json_figure(e.form_factor_per_point, 6)},
          {"method", e.method},
          {"delta_e_mean", difference(&D::mean_delta_e)},
          {"delta_e_p99", difference(&D::p99_delta_e)},
          {"rmse", difference(&D::rmse)},
          {"diff_image", e.diff_image.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(e.diff_image)}};
}

std::string render_names(const std::vector<RenderJob>& jobs) {
  std::string names;
  for (const RenderJob& job : jobs) names += (names.empty() ? "" : ", ") + job.label();
  return names;
}

// The files every render writes, for the collision check.
std::set<std::string> render_files(const std::vector<RenderJob>& jobs, const RenderOptions& options) {
  std::set<std::string> files;
  for (const RenderJob& job : jobs) {
    files.insert({job.paths.image, job.paths.stats});
    if (options.mesh) files.insert(job.paths.mesh);
    if (options.samples_image) files.insert(job.paths.samples);
  }
  return files;
}

SheetEntry entry_for(const RenderJob& job, const JobResult& result) {
  SheetEntry e;
  e.name = job.label();
  e.image = job.paths.image;
  e.method = std::string(scene::to_string(job.settings.gather.method));
  e.seconds = result.seconds;
  e.visibility_per_point = result.visibility_per_point;
  e.form_factor_per_point = result.form_factor_per_point;
  return e;
}

std::string sheet_title(const std::string& scene_file, const std::vector<RenderJob>& jobs, int reference) {
  const scene::ImageSettings& image = jobs.front().settings.image;
  std::string title = scene_file + "  " + std::to_string(image.width) + " x " + std::to_string(image.height);
  if (reference < 0) return title + "  (no reference: set one with --reference NAME)";
  return title + "  reference " + jobs[static_cast<std::size_t>(reference)].label() + ", differences x" +
         format("%.0f", kDifferenceScale);
}

// Fills `entry` with render i's difference from the reference and writes its x10 difference image; a size
// mismatch only warns. Returns an error message if the image cannot be written.
std::optional<std::string> compare_with_reference(const std::vector<RenderJob>& jobs,
                                                  const std::vector<JobResult>& results, std::size_t i, int reference,
                                                  const SheetPaths& paths, SheetEntry& entry, gather::Image& diff,
                                                  ConsoleProgress& progress) {
  const gather::Image& base = results[static_cast<std::size_t>(reference)].image;
  std::string error;
  entry.difference = gather::compare_images(base, results[i].image, error);
  if (!entry.difference) {
    progress.message("thrifty: warning: " + entry.name + " is not compared with " +
                     jobs[static_cast<std::size_t>(reference)].label() + ": " + error + "\n");
    return std::nullopt;
  }
  diff = gather::difference_image(results[i].image, base, kDifferenceScale);
  if (auto e = write_image_atomically(paths.diffs[i], diff, jobs[i].settings.image.exposure)) return e;
  entry.diff_image = paths.diffs[i];
  return std::nullopt;
}

}  // namespace

SheetPaths sheet_paths_for(const std::vector<RenderJob>& jobs) {
  SheetPaths paths;
  if (jobs.empty()) return paths;
  std::string out = without_extension(jobs.front().paths.image);
  paths.png = out + "-sheet.png";
  paths.json = out + "-sheet.json";
  for (const RenderJob& job : jobs) paths.diffs.push_back(out + "-" + job.label() + "-diff.png");
  return paths;
}

std::optional<std::string> sheet_collision(const std::vector<RenderJob>& jobs, const SheetPaths& paths,
                                           const RenderOptions& options) {
  std::set<std::string> files = render_files(jobs, options);
  std::vector<std::string> sheet{paths.png, paths.json};
  sheet.insert(sheet.end(), paths.diffs.begin(), paths.diffs.end());
  std::set<std::string> seen;
  for (const std::string& path : sheet)
    if (files.count(path) || !seen.insert(path).second)
      return "the comparison sheet writes '" + path + "', which another output of this run also writes";
  return std::nullopt;
}

std::optional<int> reference_index(const std::vector<RenderJob>& jobs, const std::string& cli_reference,
                                   const std::string& setting_reference, std::string& error) {
  const std::string& name = cli_reference.empty() ? setting_reference : cli_reference;
  if (name.empty()) return -1;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (name == "base" ? jobs[i].variant == nullptr : jobs[i].variant && jobs[i].variant->name == name)
      return static_cast<int>(i);
  std::string from = cli_reference.empty() ? "the setting reference" : "--reference";
  error = "unknown reference '" + name + "' (from " + from + "); the renders are: " + render_names(jobs);
  return std::nullopt;
}

std::string json_quoted(std::string_view text) { return json_string(text); }

std::string sheet_json(const std::string& scene_file, const std::string& reference,
                       const std::vector<SheetEntry>& entries) {
  nlohmann::ordered_json variants = nlohmann::ordered_json::array();
  for (const SheetEntry& e : entries) variants.push_back(entry_json(e));
  nlohmann::ordered_json sheet = {{"scene", scene_file},
                                  {"reference", reference.empty() ? nlohmann::ordered_json(nullptr)
                                                                  : nlohmann::ordered_json(reference)},
                                  {"variants", variants}};
  return json_text(sheet, 2);  // one line per variant
}

std::vector<std::string> picture_caption(const SheetEntry& e, bool is_reference, bool has_reference) {
  std::vector<std::string> lines{
      e.name + (is_reference ? "  (reference)" : ""), format("%.2f s  ", e.seconds) + e.method,
      format("vis %.1f", e.visibility_per_point) + format(" ff %.1f spp", e.form_factor_per_point)};
  if (has_reference && !is_reference)
    lines.push_back(e.difference ? format("dE mean %.2f", e.difference->mean_delta_e)
                                 : std::string("dE n/a: size differs"));
  return lines;
}

std::vector<std::string> difference_caption(const SheetEntry& e, const std::string& reference) {
  if (!e.difference) return {};
  return {e.name + " - " + reference + ", x" + format("%.0f", kDifferenceScale),
          format("dE p99 %.2f", e.difference->p99_delta_e) + format(" max %.2f", e.difference->max_delta_e),
          format("rmse %.4g", e.difference->rmse)};
}

gather::Image sheet_image(const std::string& title, const std::vector<SheetEntry>& entries,
                          const std::vector<const gather::Image*>& pictures, const std::vector<double>& exposures,
                          const std::vector<gather::Image>& diffs, int reference) {
  bool has_reference = reference >= 0 && static_cast<std::size_t>(reference) < entries.size();
  std::string reference_name = has_reference ? entries[static_cast<std::size_t>(reference)].name : std::string();
  std::vector<std::vector<gather::SheetCell>> rows;
  for (std::size_t first = 0; first < entries.size(); first += kSheetColumns) {
    std::vector<gather::SheetCell> images, differences;
    for (std::size_t i = first; i < entries.size() && i < first + kSheetColumns; ++i) {
      bool is_reference = has_reference && static_cast<int>(i) == reference;
      images.push_back({pictures[i], exposures[i], picture_caption(entries[i], is_reference, has_reference)});
      if (!has_reference || diffs.size() != entries.size()) continue;
      const gather::Image* diff = diffs[i].pixels.empty() ? nullptr : &diffs[i];
      differences.push_back({diff, exposures[i], difference_caption(entries[i], reference_name)});
    }
    rows.push_back(std::move(images));
    bool any = std::any_of(differences.begin(), differences.end(),
                           [](const gather::SheetCell& c) { return c.image || !c.caption.empty(); });
    if (any) rows.push_back(std::move(differences));
  }
  return gather::contact_sheet({title}, rows);
}

std::vector<std::string> delta_e_column(const std::vector<SheetEntry>& entries, int reference) {
  if (reference < 0) return {};
  std::vector<std::string> column;
  for (std::size_t i = 0; i < entries.size(); ++i)
    column.push_back(static_cast<int>(i) == reference ? std::string("ref")
                     : entries[i].difference          ? format("%.2f", entries[i].difference->mean_delta_e)
                                                      : std::string("n/a"));
  return column;
}

SheetOutcome write_comparison_sheet(const std::string& scene_file, const std::vector<RenderJob>& jobs,
                                    const std::vector<JobResult>& results, int reference, const SheetPaths& paths,
                                    ConsoleProgress& progress) {
  SheetOutcome outcome;
  std::vector<const gather::Image*> pictures;
  std::vector<double> exposures;
  std::vector<gather::Image> diffs(reference >= 0 ? jobs.size() : 0);
  for (std::size_t i = 0; i < jobs.size() && i < results.size(); ++i) {
    outcome.entries.push_back(entry_for(jobs[i], results[i]));
    pictures.push_back(&results[i].image);
    exposures.push_back(jobs[i].settings.image.exposure);
    if (reference < 0 || static_cast<int>(i) == reference) continue;
    if (auto e = compare_with_reference(jobs, results, i, reference, paths, outcome.entries.back(), diffs[i], progress))
      return (outcome.error = *e), outcome;
  }
  gather::Image sheet =
      sheet_image(sheet_title(scene_file, jobs, reference), outcome.entries, pictures, exposures, diffs, reference);
  if (auto e = write_image_atomically(paths.png, sheet, 1.0)) return (outcome.error = *e), outcome;
  std::string name = reference >= 0 ? jobs[static_cast<std::size_t>(reference)].label() : std::string();
  if (auto e = write_text_atomically(paths.json, sheet_json(scene_file, name, outcome.entries)))
    return (outcome.error = *e), outcome;
  outcome.summary = "thrifty: wrote " + paths.png + " (" + std::to_string(sheet.width) + " x " +
                    std::to_string(sheet.height) + ") and " + paths.json + "\n";
  return outcome;
}

}  // namespace thrifty::cli
