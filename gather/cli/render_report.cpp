#include "gather/cli/render_report.h"

#include <cstdio>

namespace thrifty::cli {
namespace {

std::string phase_times(const scene::Statistics& stats) {
  std::string out;
  const char* phases[][2] = {{"time.parse", "parse"},
                             {"time.geometry", "geometry"},
                             {"time.radiosity", "radiosity solved"},
                             {"time.solution.load", "solution loaded"},
                             {"time.solution.save", "solution saved"},
                             {"time.gather", "gather"},
                             {"time.write", "writing"}};
  for (const auto& [key, name] : phases)
    if (stats.has(key)) out += (out.empty() ? "" : ", ") + std::string(name) + format(" %.2f s", stats.get(key));
  if (stats.get("radiosity.reused") > 0) out += " (solution reused from the previous render)";
  return out;
}

std::string sizes(const scene::Statistics& stats) {
  std::string out = format("%.0f input triangles", stats.get("input.triangles"));
  if (stats.has("solution.leaf_triangles"))
    out += format(", %.0f leaf triangles", stats.get("solution.leaf_triangles")) +
           format(", %.0f links", stats.get("solution.links"));
  return out;
}

}  // namespace

std::string format(const char* pattern, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, pattern, value);
  return buf;
}

std::string summary_paragraph(const RenderJob& job, const scene::Statistics& stats) {
  const scene::Settings& s = job.settings;
  std::string out = "thrifty: wrote " + job.paths.image + " (" + std::to_string(s.image.width) + " x " +
                    std::to_string(s.image.height) + ", " + std::string(scene::to_string(s.gather.method));
  if (job.variant) out += ", variant " + job.variant->name;
  if (job.camera) out += ", camera " + job.camera->name;
  out += ") in" + format(" %.2f s: ", stats.get("time.total")) + phase_times(stats) + "; " + sizes(stats) + ".";
  if (stats.get("samples.visibility_per_point") > 0 || stats.get("samples.form_factor_per_point") > 0) {
    double N = s.gather.samples;
    double vis = stats.get("samples.visibility_per_point"), ff = stats.get("samples.form_factor_per_point");
    out += format(" Per shading point: %.1f visibility", vis) + format(" and %.1f form-factor samples", ff) +
           format(" (%.3f N", vis / N) + format(", %.3f N", ff / N) + format(", N = %.0f).", N);
  }
  if (s.gather.coherence > 0 && stats.get("gather.coherence_blocks") > 0)
    out += format(" Image-space coherence gathered %.1f%% of the samples.",
                  100.0 * stats.get("gather.coherence_evaluated_fraction"));
  return out + " Figures in " + job.paths.stats + ".\n";
}

std::string variant_table(const std::vector<RenderJob>& jobs, const std::vector<JobResult>& results,
                          const std::vector<std::string>& delta_e) {
  bool with_delta_e = delta_e.size() == jobs.size() && !jobs.empty();
  std::string out = std::string("variant              seconds   visibility/pt  form-factor/pt  ") +
                    (with_delta_e ? "dE mean  " : "") + "image\n";
  for (std::size_t i = 0; i < jobs.size() && i < results.size(); ++i) {
    char row[512];
    std::snprintf(row, sizeof row, "%-20s %7.2f   %13.1f  %14.1f  ", jobs[i].full_label().c_str(), results[i].seconds,
                  results[i].visibility_per_point, results[i].form_factor_per_point);
    out += row;
    if (with_delta_e) {
      std::snprintf(row, sizeof row, "%7s  ", delta_e[i].c_str());
      out += row;
    }
    out += jobs[i].paths.image + "\n";
  }
  return out;
}

}  // namespace thrifty::cli
