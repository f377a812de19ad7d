// image_finite_check IMAGE: exits 0 if every channel of every pixel is finite, 1 (naming the first bad pixel)
// if one is NaN or infinite, 2 if the image cannot be read. Used by the degenerate-scene tests.
#include <cmath>
#include <cstdio>

#include "gather/image/image_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: image_finite_check IMAGE\n");
    return 2;
  }
  const thrifty::gather::ReadImageResult read = thrifty::gather::read_image(argv[1]);
  if (!read.ok()) {
    std::fprintf(stderr, "image_finite_check: %s\n", read.error.c_str());
    return 2;
  }
  const thrifty::gather::Image& image = read.image;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 p = image.at(x, y);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        std::fprintf(stderr, "image_finite_check: %s: pixel (%d, %d) is (%g, %g, %g)\n", argv[1], x, y, p.x, p.y,
                     p.z);
        return 1;
      }
    }
  std::printf("%s: %d x %d pixels, all finite\n", argv[1], image.width, image.height);
  return 0;
}
