// Golden-image check: renders one scene with the thrifty binary and compares it with its reference EXR.
// Passes on a mean CIELAB Delta E and a bad-pixel budget, not on exact equality (other CPUs take other Embree
// code paths). On failure it writes the actual, the reference and a x10 difference image into the output folder.
//
//   golden_check THRIFTY SCENE REFERENCE OUT_DIR [--mean-delta-e X] [--bad-delta-e Y] [--bad-fraction Z]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "gather/image/cielab.h"
#include "gather/image/compare.h"
#include "gather/image/image_io.h"

namespace fs = std::filesystem;
using thrifty::gather::Image;

namespace {

struct Budget {
  double mean_delta_e = 0.5;  // mean CIELAB Delta E over the image
  double bad_delta_e = 5.0;   // a pixel further than this is "bad"
  double bad_fraction = 0.01; // share of bad pixels allowed
};

double bad_share(const Image& a, const Image& b, double threshold) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    if (thrifty::gather::delta_e(thrifty::gather::to_lab(a.pixels[i]), thrifty::gather::to_lab(b.pixels[i])) >
        threshold)
      ++bad;
  return a.pixels.empty() ? 0.0 : static_cast<double>(bad) / a.pixels.size();
}

int fail_with_images(const Image& actual, const Image& reference, const fs::path& out, const std::string& name) {
  thrifty::gather::write_image((out / (name + "-actual.exr")).string(), actual);
  thrifty::gather::write_image((out / (name + "-reference.exr")).string(), reference);
  thrifty::gather::write_image((out / (name + "-diff.png")).string(),
                               thrifty::gather::difference_image(actual, reference, 10.0));
  std::fprintf(stderr, "golden: wrote %s-{actual,reference}.exr and %s-diff.png (x10) in %s\n", name.c_str(),
               name.c_str(), out.string().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: golden_check THRIFTY SCENE REFERENCE OUT_DIR [--mean-delta-e X] [--bad-delta-e Y] "
                         "[--bad-fraction Z]\n");
    return 2;
  }
  Budget budget;
  for (int i = 5; i + 1 < argc; i += 2) {
    std::string flag = argv[i];
    double value = std::atof(argv[i + 1]);
    if (flag == "--mean-delta-e") budget.mean_delta_e = value;
    else if (flag == "--bad-delta-e") budget.bad_delta_e = value;
    else if (flag == "--bad-fraction") budget.bad_fraction = value;
  }
  fs::path scene = argv[2], reference_path = argv[3], out = argv[4];
  std::string name = scene.stem().string();
  fs::create_directories(out);
  fs::path actual_path = out / (name + ".exr");
  std::string command = std::string("\"") + argv[1] + "\" render \"" + scene.string() + "\" -o \"" +
                        actual_path.string() + "\" --quiet";
  if (int status = std::system(command.c_str()); status != 0) {
    std::fprintf(stderr, "golden: '%s' failed with status %d\n", command.c_str(), status);
    return 1;
  }
  auto actual = thrifty::gather::read_image(actual_path.string());
  auto reference = thrifty::gather::read_image(reference_path.string());
  if (!actual.ok() || !reference.ok()) {
    std::fprintf(stderr, "golden: %s\n", (actual.ok() ? reference.error : actual.error).c_str());
    return 1;
  }
  std::string error;
  auto difference = thrifty::gather::compare_images(reference.image, actual.image, error);
  if (!difference) {
    std::fprintf(stderr, "golden: %s\n", error.c_str());
    return fail_with_images(actual.image, reference.image, out, name);
  }
  double bad = bad_share(reference.image, actual.image, budget.bad_delta_e);
  std::printf("golden %s: mean Delta E %.4f (budget %.2f), p99 %.3f, bad pixels %.3f%% (budget %.2f%% over %.1f)\n",
              name.c_str(), difference->mean_delta_e, budget.mean_delta_e, difference->p99_delta_e, 100 * bad,
              100 * budget.bad_fraction, budget.bad_delta_e);
  if (difference->mean_delta_e > budget.mean_delta_e || bad > budget.bad_fraction)
    return fail_with_images(actual.image, reference.image, out, name);
  return 0;
}
