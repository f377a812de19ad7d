// The analytic point-to-triangle form factor against closed forms and against Monte Carlo integration.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "solver/form_factor.h"

namespace thrifty::solver {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A rectangle o, o+u, o+u+v, o+v as two triangles, front facing along cross(u, v).
double rectangle_ff(glm::vec3 x, glm::vec3 n, glm::vec3 o, glm::vec3 u, glm::vec3 v) {
  return point_to_triangle_form_factor(x, n, o, o + u, o + u + v) +
         point_to_triangle_form_factor(x, n, o, o + u + v, o + v);
}

// Parallel rectangle a x b at height c, the point below one corner (Howell's catalogue).
double parallel_corner(double a, double b, double c) {
  double A = a / c, B = b / c;
  return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
          B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
         (2 * kPi);
}

// Perpendicular rectangle, length l along the planes' intersection line, height h; the point at distance c from
// the line, opposite one corner.
double perpendicular_corner(double l, double h, double c) {
  double X = h / l, Y = c / l, R = std::sqrt(X * X + Y * Y);
  return (std::atan(1 / Y) - Y / R * std::atan(1 / R)) / (2 * kPi);
}

TEST(FormFactor, ParallelRectangleAtCornerMatchesClosedForm) {
  // A point below a corner of a parallel rectangle sees exactly Howell's closed form.
  for (auto [a, b, c] : {std::tuple{1.0, 1.0, 1.0}, {2.0, 0.5, 0.7}, {0.3, 3.0, 2.0}}) {
    glm::vec3 o(0, 0, c), u(0, b, 0), v(a, 0, 0);  // cross(u, v) = -z: faces the point
    double f = rectangle_ff(glm::vec3(0), glm::vec3(0, 0, 1), o, glm::vec3(u), glm::vec3(v));
    EXPECT_NEAR(f, parallel_corner(a, b, c), 1e-6) << a << " " << b << " " << c;
  }
}

TEST(FormFactor, UnitSquareAboveCentreIsFourCorners) {
  // Below the centre of a unit square at height 1 the form factor is four quarter squares, 0.2395...
  double f = rectangle_ff(glm::vec3(0.5f, 0.5f, 0), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 1, 0),
                          glm::vec3(1, 0, 0));
  EXPECT_NEAR(f, 4 * parallel_corner(0.5, 0.5, 1.0), 1e-6);
}

TEST(FormFactor, PerpendicularRectangleAtCornerMatchesClosedForm) {
  // A point on the floor facing up, a wall rising from the x axis: Howell's perpendicular closed form.
  for (auto [l, h, c] : {std::tuple{1.0, 1.0, 1.0}, {1.0, 2.0, 0.5}, {2.0, 1.0, 0.5}}) {
    glm::vec3 x(0, c, 0), n(0, 0, 1);
    glm::vec3 up(0, 0, h), along(l, 0, 0);  // cross(up, along) = +y: the wall faces the point
    double f = rectangle_ff(x, n, glm::vec3(0), up, along);
    EXPECT_NEAR(f, perpendicular_corner(l, h, c), 1e-6) << l << " " << h << " " << c;
  }
}

TEST(FormFactor, BehindEitherSideIsZero) {
  // A point behind the sender, or a sender behind the point's tangent plane, exchanges nothing.
  glm::vec3 p0(0, 0, 1), p1(0, 1, 1), p2(1, 0, 1);  // faces -z
  EXPECT_EQ(point_to_triangle_form_factor(glm::vec3(0, 0, 2), glm::vec3(0, 0, -1), p0, p1, p2), 0.0f);
  EXPECT_EQ(point_to_triangle_form_factor(glm::vec3(0, 0, 0), glm::vec3(0, 0, -1), p0, p1, p2), 0.0f);
  EXPECT_GT(point_to_triangle_form_factor(glm::vec3(0, 0, 0), glm::vec3(0, 0, 1), p0, p1, p2), 0.0f);
}

TEST(FormFactor, RandomConfigurationsMatchMonteCarlo) {
  // Random triangles and tilted points, partly behind the tangent plane: the analytic value is the integral of
  // cos+ cos+ / (pi r^2) over the triangle, within 4 standard errors of a Monte Carlo estimate.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> U(-1.0f, 1.0f);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int tested = 0;
  for (int config = 0; tested < 12 && config < 100; ++config) {
    glm::vec3 p0(U(rng), U(rng), 2 + U(rng)), p1(U(rng), U(rng), 2 + U(rng)), p2(U(rng), U(rng), 2 + U(rng));
    glm::vec3 n = glm::normalize(glm::vec3(U(rng), U(rng), 1.0f + U(rng)));
    glm::vec3 cr = glm::cross(p1 - p0, p2 - p0);
    if (glm::dot(cr, glm::vec3(0) - p0) <= 0) std::swap(p1, p2), cr = -cr;  // face the origin
    double area = 0.5 * glm::length(cr);
    if (area < 0.2) continue;
    glm::vec3 ns = glm::normalize(cr);
    const int N = 100000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < N; ++i) {
      double su = std::sqrt(unit(rng)), v = unit(rng);
      glm::vec3 y = float(1 - su) * p0 + float(su * (1 - v)) * p1 + float(su * v) * p2;
      glm::vec3 d = y;
      double r2 = glm::dot(d, d);
      double g = std::max(0.0f, glm::dot(n, d)) * std::max(0.0f, -glm::dot(ns, d)) / (kPi * r2 * r2) * area;
      sum += g;
      sum2 += g * g;
    }
    double mean = sum / N, se = std::sqrt(std::max(0.0, sum2 / N - mean * mean) / N);
    double f = point_to_triangle_form_factor(glm::vec3(0), n, p0, p1, p2);
    EXPECT_NEAR(f, mean, 4 * se + 1e-5) << "configuration " << config;
    ++tested;
  }
  EXPECT_EQ(tested, 12);
}

}  // namespace
}  // namespace thrifty::solver
