// `thrifty check`: parse and validate, then print what the scene holds and every setting in force.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "gather/cli/commands.h"
#include "gather/cli/interrupt.h"
#include "gather/cli/scene_setup.h"

namespace thrifty::cli {
namespace {

std::string vec_text(glm::vec3 v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "<%g, %g, %g>", v.x, v.y, v.z);
  return buf;
}

std::string camera_text(const std::optional<scene::Camera>& c) {
  if (!c) return "none (thrifty render needs one)";
  char fov[32];
  std::snprintf(fov, sizeof fov, "%g", c->fov);
  return "location " + vec_text(c->location) + ", look_at " + vec_text(c->look_at) + ", up " + vec_text(c->up) +
         ", fov " + fov;
}

// One line per named camera, for --camera NAME.
std::string named_cameras_text(const scene::Scene& scene) {
  std::string out;
  for (const scene::Camera& c : scene.named_cameras) {
    std::string quoted = "\"" + c.name + "\"";
    out += "  camera " + quoted + std::string(quoted.size() < 12 ? 12 - quoted.size() : 1, ' ') + camera_text(c) + "\n";
  }
  return out;
}

std::string counts_text(const scene::Scene& scene) {
  std::string names;
  for (const scene::Variant& v : scene.variants) names += (names.empty() ? ": " : ", ") + v.name;
  return "  objects    " + std::to_string(scene.meshes.size()) + "\n  triangles  " +
         std::to_string(scene.triangle_count()) + "\n  emitters   " + std::to_string(scene.emitters().size()) +
         "\n  materials  " + std::to_string(scene.materials.size()) + "\n  variants   " +
         std::to_string(scene.variants.size()) + names + "\n  camera     " + camera_text(scene.camera) + "\n" +
         named_cameras_text(scene);
}

// Every setting of the table with its value; '*' and the default mark the changed ones.
std::string settings_text(const scene::Settings& settings) {
  const scene::Settings defaults;
  std::string out;
  for (const scene::SettingInfo& info : scene::setting_table()) {
    std::string value = scene::setting_text(settings, info.key);
    bool changed = value != scene::setting_text(defaults, info.key);
    char row[512];
    std::snprintf(row, sizeof row, "%c %-22.*s %-12s%s%s\n", changed ? '*' : ' ', static_cast<int>(info.key.size()),
                  info.key.data(), value.c_str(), changed ? "  default " : "",
                  changed ? std::string(info.default_text).c_str() : "");
    out += row;
  }
  return out;
}

}  // namespace

int run_check(const RenderOptions& options) {
  ConsoleProgress progress(true, false);
  InterruptGuard guard(progress);
  double seconds = 0.0;
  std::optional<lang::ParseResult> parsed = load_scene(options, progress, seconds);
  if (progress.cancelled()) return print_error("interrupted"), kExitInterrupted;
  if (!parsed) return kExitBadInput;
  const scene::Scene& scene = parsed->scene;
  std::string error;
  auto variants = select_variants(scene, options.variant == "all" ? std::string() : options.variant, error);
  if (!variants) return print_error(error), kExitBadInput;
  std::optional<scene::Settings> settings = settings_in_force(scene, variants->front(), options, error);
  if (!settings) return print_error(error), kExitBadInput;
  std::string title = variants->front() ? "settings of variant '" + variants->front()->name + "'" : "settings";
  std::string out = options.scene_file + ": ok\n" + counts_text(scene) + title + " ('*': changed from the default)\n" +
                    settings_text(*settings);
  if (auto absurd = refuse_absurd(*settings)) out += "warning: " + *absurd + "\n";
  if (auto big = refuse_too_big(*settings, false, false)) out += "warning: " + *big + "\n";
  // A full disk or a closed pipe must not pass for success (`thrifty check scene > /dev/full`).
  if (std::fwrite(out.data(), 1, out.size(), stdout) != out.size() || std::fflush(stdout) != 0)
    return print_error("cannot write the summary to stdout: " + std::string(std::strerror(errno))), kExitInternal;
  return kExitOk;
}

}  // namespace thrifty::cli
