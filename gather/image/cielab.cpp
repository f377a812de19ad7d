#include "gather/image/cielab.h"

#include <cmath>

#include <glm/common.hpp>

#include "lang/numerics/luminance.h"

namespace thrifty::gather {
namespace {

// D65 reference white in XYZ (docs/gather.md G5).
constexpr float kXn = 0.9505f, kYn = 1.0f, kZn = 1.089f;
constexpr float kDelta = 6.0f / 29.0f;

float lab_f(float q) {
  if (q > kDelta * kDelta * kDelta) return std::cbrt(q);
  return q / (3.0f * kDelta * kDelta) + 4.0f / 29.0f;
}

}  // namespace

Lab to_lab(glm::vec3 rgb) {
  rgb = glm::max(rgb, glm::vec3(0.0f));
  float X = 0.4124f * rgb.x + 0.3576f * rgb.y + 0.1805f * rgb.z;
  float Y = numerics::luminance(rgb);
  float Z = 0.0193f * rgb.x + 0.1192f * rgb.y + 0.9505f * rgb.z;
  float fx = lab_f(X / kXn), fy = lab_f(Y / kYn), fz = lab_f(Z / kZn);
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

float delta_e(Lab p, Lab q) {
  float dL = p.L - q.L, da = p.a - q.a, db = p.b - q.b;
  return std::sqrt(dL * dL + da * da + db * db);
}

}  // namespace thrifty::gather
