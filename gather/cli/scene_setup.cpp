#include "gather/cli/scene_setup.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "lang/scene/statistics.h"

namespace thrifty::cli {

void print_error(std::string_view message) {
  std::fprintf(stderr, "thrifty: %.*s\n", static_cast<int>(message.size()), message.data());
}

std::optional<lang::ParseResult> load_scene(const RenderOptions& options, ConsoleProgress& progress, double& seconds,
                                            std::optional<double> frame_clock) {
  lang::ParseOptions parse_options;
  parse_options.clock = frame_clock;
  parse_options.include_dirs = options.include_dirs;
  parse_options.defines = options.defines;
  parse_options.progress = &progress;
  std::error_code ec;
  for (const std::string& dir : options.include_dirs)
    if (!std::filesystem::is_directory(dir, ec))
      progress.message("thrifty: warning: -I " + dir + ": " +
                       (std::filesystem::exists(dir, ec) ? "not a folder" : "no such folder") + "; ignored\n");
  scene::Stopwatch clock;
  progress.begin("parse", 0);
  lang::ParseResult result = lang::parse_file(options.scene_file, parse_options);
  progress.end();
  seconds = clock.seconds();
  if (result.interrupted) return std::nullopt;
  if (!result.diagnostics.items.empty()) progress.message(result.diagnostics.format_all());
  if (!result.ok()) return std::nullopt;
  return result;
}

std::optional<std::vector<const scene::Variant*>> select_variants(const scene::Scene& scene,
                                                                  const std::string& selection, std::string& error) {
  std::vector<const scene::Variant*> out;
  if (selection.empty()) return std::vector<const scene::Variant*>{nullptr};
  if (selection == "all") {
    out.push_back(nullptr);
    for (const scene::Variant& v : scene.variants) out.push_back(&v);
    return out;
  }
  if (const scene::Variant* v = scene.find_variant(selection)) return std::vector<const scene::Variant*>{v};
  std::string names;
  for (const scene::Variant& v : scene.variants) names += (names.empty() ? "" : ", ") + v.name;
  error = "unknown variant '" + selection + "'; " +
          (names.empty() ? std::string("the scene has no variants") : "the scene has: " + names);
  return std::nullopt;
}

std::optional<std::vector<const scene::Camera*>> select_cameras(const scene::Scene& scene, const std::string& selection,
                                                                std::string& error) {
  if (selection.empty()) return std::vector<const scene::Camera*>{nullptr};
  std::vector<const scene::Camera*> out;
  if (selection == "all") {
    if (scene.camera && scene.camera->name.empty()) out.push_back(nullptr);
    for (const scene::Camera& c : scene.named_cameras) out.push_back(&c);
    return out;
  }
  if (const scene::Camera* c = scene.find_camera(selection)) return std::vector<const scene::Camera*>{c};
  std::string names;
  for (const scene::Camera& c : scene.named_cameras) names += (names.empty() ? "" : ", ") + c.name;
  error = "unknown camera '" + selection + "'; " +
          (names.empty() ? std::string("the scene has no named cameras") : "the scene has: " + names);
  return std::nullopt;
}

std::optional<scene::Settings> settings_in_force(const scene::Scene& scene, const scene::Variant* variant,
                                                 const RenderOptions& options, std::string& error) {
  scene::Settings s = variant ? scene::resolve(scene.settings, *variant) : scene.settings;
  for (const auto& [key, text] : options.sets)
    if (std::optional<std::string> refused = scene::apply_setting(s, key, typed_setting_value(text))) {
      error = "--set " + key + "=" + text + ": " + *refused;
      return std::nullopt;
    }
  if (options.seed) s.seed = *options.seed;
  if (options.threads) s.threads = *options.threads;
  if (!options.cache.empty()) s.solution_cache = options.cache;
  return s;
}

std::optional<std::string> refuse_absurd(const scene::Settings& s) {
  constexpr std::uint64_t kMostSamples = std::uint64_t(1) << 31;
  std::uint64_t aa = static_cast<std::uint64_t>(s.gather.antialias);
  std::uint64_t samples =
      static_cast<std::uint64_t>(s.image.width) * static_cast<std::uint64_t>(s.image.height) * aa * aa;
  if (samples <= kMostSamples) return std::nullopt;
  return "image.width * image.height * gather.antialias^2 = " + std::to_string(s.image.width) + " * " +
         std::to_string(s.image.height) + " * " + std::to_string(aa) + "^2 = " + std::to_string(samples) +
         " camera samples, more than 2^31; lower one of these settings";
}

std::uint64_t physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? std::uint64_t(pages) * std::uint64_t(size) : 0;
}

std::optional<std::string> refuse_too_big(const scene::Settings& s, bool mesh, bool samples_image,
                                          std::uint64_t memory_bytes) {
  const std::uint64_t per_pixel = 64 + (mesh ? 32 : 0) + (samples_image ? 12 : 0);
  const std::uint64_t pixels = std::uint64_t(s.image.width) * std::uint64_t(s.image.height);
  const std::uint64_t need = pixels * per_pixel + (std::uint64_t(256) << 20);  // plus the program and the scene
  if (memory_bytes == 0 || need <= memory_bytes) return std::nullopt;
  char text[256];
  std::snprintf(text, sizeof text,
                "image.width * image.height = %d * %d pixels need about %.1f GB of memory (%llu bytes a pixel), "
                "more than this machine's %.1f GB; lower the image size",
                s.image.width, s.image.height, double(need) / 1e9, static_cast<unsigned long long>(per_pixel),
                double(memory_bytes) / 1e9);
  return std::string(text);
}

}  // namespace thrifty::cli
