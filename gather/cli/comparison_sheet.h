#pragma once
/// The comparison sheet of `thrifty render --variant all`: every render side by side with its name, time and
/// sample averages, and against a reference render its CIELAB Delta E, RMSE and a x10 difference image.
/// Written beside the base render's image (OUT is its path without extension): OUT-sheet.png, OUT-sheet.json,
/// and OUT-NAME-diff.png per render compared with the reference.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gather/cli/console_progress.h"
#include "gather/cli/render_job.h"
#include "gather/image/compare.h"
#include "gather/image/contact_sheet.h"

namespace thrifty::cli {

/// Scale of the difference images: |render - reference| * kDifferenceScale.
inline constexpr double kDifferenceScale = 10.0;
/// Most renders side by side in one row of the sheet; more wrap onto further rows.
inline constexpr int kSheetColumns = 4;

/// The files of the sheet; `diffs[i]` belongs to jobs[i].
struct SheetPaths {
  std::string png;                 ///< OUT-sheet.png
  std::string json;                ///< OUT-sheet.json
  std::vector<std::string> diffs;  ///< OUT-NAME-diff.png, NAME the job's label ("base" for the base)
};

/// The sheet's paths for `jobs`, OUT taken from jobs.front() (the base with --variant all).
SheetPaths sheet_paths_for(const std::vector<RenderJob>& jobs);

/// Refuses a sheet file that another render would also write (its image or statistics, and with --mesh or
/// --samples-image those files too): an error message naming the path, or nullopt.
std::optional<std::string> sheet_collision(const std::vector<RenderJob>& jobs, const SheetPaths& paths,
                                           const RenderOptions& options);

/// The index in `jobs` of the reference render: `cli_reference` (--reference) if not empty, else
/// `setting_reference` (the setting `reference`); "base" names the base settings (even if a variant is also
/// called base). -1 if neither names one. An unknown name: nullopt, with `error` listing the names.
std::optional<int> reference_index(const std::vector<RenderJob>& jobs, const std::string& cli_reference,
                                   const std::string& setting_reference, std::string& error);

/// One render's figures on the sheet.
struct SheetEntry {
  std::string name;      ///< "base" or the variant's name
  std::string image;     ///< path of its image
  std::string method;    ///< gather.method
  double seconds = 0.0;  ///< radiosity (or its reuse) + gather + writing
  double visibility_per_point = 0.0;
  double form_factor_per_point = 0.0;
  std::optional<gather::ImageDifference> difference;  ///< against the reference; none for the reference itself
  std::string diff_image;                             ///< path of the difference image written; empty: none
};

/// `text` as a JSON string, quotes included: '"', '\\' and control characters escaped.
std::string json_quoted(std::string_view text);

/// OUT-sheet.json: {"scene": ..., "reference": name or null, "variants": [one object per entry]}, each variant
/// with name, image, seconds, avg_vis_samples, avg_ff_samples, method, delta_e_mean, delta_e_p99, rmse,
/// diff_image (null where there is no reference or for the reference itself). Ends with a newline.
std::string sheet_json(const std::string& scene_file, const std::string& reference,
                       const std::vector<SheetEntry>& entries);

/// The caption under a render's picture: name, seconds and method, samples per pixel, and Delta E against the
/// reference when there is one.
std::vector<std::string> picture_caption(const SheetEntry& entry, bool is_reference, bool has_reference);

/// The caption under a difference image.
std::vector<std::string> difference_caption(const SheetEntry& entry, const std::string& reference);

/// The whole sheet as an image (display values; write at exposure 1): a title, then rows of at most
/// kSheetColumns pictures (`pictures[i]` shown at `exposures[i]`), each row followed by one of their difference
/// images when there is a reference (`reference` indexes `entries`, -1: none; then `diffs` has one image per
/// entry, empty for the reference itself and for renders not compared).
gather::Image sheet_image(const std::string& title, const std::vector<SheetEntry>& entries,
                          const std::vector<const gather::Image*>& pictures, const std::vector<double>& exposures,
                          const std::vector<gather::Image>& diffs, int reference);

/// The "dE mean" column of the --variant all table: the mean Delta E of each entry against the reference, "ref"
/// for the reference itself, "n/a" where the sizes differ; empty without a reference.
std::vector<std::string> delta_e_column(const std::vector<SheetEntry>& entries, int reference);

/// What write_comparison_sheet did.
struct SheetOutcome {
  std::vector<SheetEntry> entries;  ///< one per render, in job order
  std::string summary;              ///< the line to print: the files written and the sheet's size
  std::string error;                ///< empty on success
};

/// Compares every render with the reference (`reference` indexes `jobs`, -1: none), writes the difference
/// images, the sheet and its JSON, each atomically. A size mismatch with the reference only warns (through
/// `progress`); a file that cannot be written stops it with `error` set.
SheetOutcome write_comparison_sheet(const std::string& scene_file, const std::vector<RenderJob>& jobs,
                                    const std::vector<JobResult>& results, int reference, const SheetPaths& paths,
                                    ConsoleProgress& progress);

}  // namespace thrifty::cli
