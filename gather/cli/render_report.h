#pragma once
/// The text `thrifty render` prints when it is done: one paragraph per render, and for --variant all a table.
#include <string>
#include <vector>

#include "gather/cli/render_job.h"

namespace thrifty::cli {

/// One number through a printf pattern ("%.2f"), for the report texts and the comparison sheet.
std::string format(const char* pattern, double value);

/// One paragraph (ending in a newline): what was written, the times per phase, the sizes, the sample averages.
/// Reads the figures run_job put in `stats` ("time.*", "solution.*", "samples.*").
std::string summary_paragraph(const RenderJob& job, const scene::Statistics& stats);

/// For --variant all: one row per job with its time and sample averages, and a "dE mean" column of the texts in
/// `delta_e` (one per job) unless it is empty.
std::string variant_table(const std::vector<RenderJob>& jobs, const std::vector<JobResult>& results,
                          const std::vector<std::string>& delta_e = {});

}  // namespace thrifty::cli
