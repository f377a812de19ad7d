// `thrifty compare A B`: radiance RMSE and CIELAB Delta E, and optionally a difference image.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "gather/cli/atomic_file.h"
#include "gather/cli/commands.h"
#include "gather/cli/scene_setup.h"
#include "gather/image/compare.h"
#include "gather/image/image_io.h"

namespace thrifty::cli {
namespace {

// A PFM header ("PF\n W H\n scale\n") whose pixels cannot fit in the file, which OpenImageIO would try to allocate
// (100000 x 100000: std::bad_alloc). Other formats are compressed or checked by their readers.
std::optional<std::string> pfm_size_error(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".pfm") return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  double width = 0, height = 0, scale = 0;
  if (!(in >> magic >> width >> height >> scale) || (magic != "PF" && magic != "Pf")) return std::nullopt;
  in.get();
  const double channels = magic == "PF" ? 3 : 1;
  std::error_code ec;
  const double body = double(std::filesystem::file_size(path, ec)) - double(in.tellg());
  if (ec || width * height * channels * 4 <= body) return std::nullopt;
  char text[64];
  std::snprintf(text, sizeof text, "%.0f x %.0f", width, height);
  return "cannot read '" + path + "': its PFM header says " + text + " pixels, more than the file's " +
         std::to_string(static_cast<long long>(body)) + " bytes of pixels hold";
}

std::size_t non_finite_pixels(const gather::Image& image) {
  std::size_t n = 0;
  for (const glm::vec3& p : image.pixels) n += !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  return n;
}

std::optional<std::string> read_input(const std::string& path, gather::ReadImageResult& out) {
  if (auto e = pfm_size_error(path)) return e;
  out = gather::read_image(path);
  if (!out.ok()) return out.error;
  if (std::size_t n = non_finite_pixels(out.image))
    return path + ": " + std::to_string(n) + " of " + std::to_string(out.image.pixels.size()) +
           " pixels are not finite (NaN or infinite); the figures would be meaningless";
  return std::nullopt;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return a == b || std::filesystem::equivalent(a, b, ec);
}

}  // namespace

int run_compare(const CompareOptions& options) {
  if (!options.diff.empty()) {
    if (auto bad = check_output_path(options.diff, true)) return print_error(*bad), kExitBadInput;
    for (const std::string& input : {options.a, options.b})
      if (same_file(options.diff, input))
        return print_error("--diff " + options.diff + " would overwrite the input image " + input), kExitBadInput;
  }
  gather::ReadImageResult a, b;
  if (auto e = read_input(options.a, a)) return print_error(*e), kExitBadInput;
  if (auto e = read_input(options.b, b)) return print_error(*e), kExitBadInput;
  std::string error;
  std::optional<gather::ImageDifference> d = gather::compare_images(a.image, b.image, error);
  if (!d) return print_error(options.a + " and " + options.b + ": " + error), kExitBadInput;
  std::printf("%s vs %s (%d x %d)\n", options.a.c_str(), options.b.c_str(), a.image.width, a.image.height);
  std::printf("  RMSE              %.6g\n", d->rmse);
  std::printf("  Delta E mean      %.4g\n", d->mean_delta_e);
  std::printf("  Delta E 99th pct  %.4g\n", d->p99_delta_e);
  std::printf("  Delta E max       %.4g\n", d->max_delta_e);
  std::fflush(stdout);
  if (!options.diff.empty()) {
    gather::Image diff = gather::difference_image(a.image, b.image, options.scale);
    if (auto e = write_image_atomically(options.diff, diff, 1.0)) return print_error(*e), kExitInternal;
  }
  return kExitOk;
}

}  // namespace thrifty::cli
