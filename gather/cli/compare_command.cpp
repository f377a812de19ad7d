// `thrifty compare A B`: radiance RMSE and CIELAB Delta E, and optionally a difference image.
#include <cstdio>

#include "gather/cli/atomic_file.h"
#include "gather/cli/commands.h"
#include "gather/cli/scene_setup.h"
#include "gather/image/compare.h"
#include "gather/image/image_io.h"

namespace thrifty::cli {

int run_compare(const CompareOptions& options) {
  if (!options.diff.empty())
    if (auto bad = check_output_path(options.diff, true)) return print_error(*bad), kExitBadInput;
  gather::ReadImageResult a = gather::read_image(options.a);
  if (!a.ok()) return print_error(a.error), kExitBadInput;
  gather::ReadImageResult b = gather::read_image(options.b);
  if (!b.ok()) return print_error(b.error), kExitBadInput;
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
