// POV-Ray's light_source becomes emitting geometry, and POV-Ray's infinite plane a square well beyond the scene.
// Both are finished once the whole file is read: a light's power is matched where the camera looks, a plane is
// sized to the scene's bounds.
//
// Paper-independent, the light's power: a POV-Ray point light of colour C lights a diffuse surface of reflectance
// rho at angle theta to a pixel value rho * C * cos(theta), at any distance (fade_distance and fade_power give
// the attenuation 2 / (1 + (d / fade_distance)^fade_power)). thrifty's pixel is the radiance rho * H / pi, so the
// irradiance must be H = pi * C * cos(theta) * attenuation; a point source of intensity I gives H = I cos(theta) / d^2.
// An inverse-square source cannot match at every distance, so it matches at d0, the light's distance to the
// camera's look_at point: I = pi * C * d0^2 * attenuation(d0). With fade_power 2 that tends to the exact far field
// I = 2 pi C fade_distance^2. A sphere of radius r and radiance L has intensity L * pi * r^2, so L = I / (pi r^2).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "lang/statements.h"

namespace thrifty::lang {
namespace {

/// A light's emitter radius (point light, spotlight disc) as a fraction of its distance d0.
constexpr double kLightRadiusFraction = 0.01;

// A light keyword: a name, or one of the words fade_distance, fade_power, radius, falloff, tightness.
bool is_name(const Item& item, std::string_view w) {
  if (kind_of(*item.node) == ItemKind::word) return word_of(item) == w;
  return kind_of(*item.node) == ItemKind::expression && item.node->is(NodeKind::identifier) && item.node->string() == w;
}

glm::dvec3 apply(const glm::mat4& m, glm::dvec3 p, float w) { return glm::dvec3(m * glm::vec4(glm::vec3(p), w)); }

}  // namespace

void transform_light(PendingLight& l, const glm::mat4& m) {
  l.position = apply(m, l.position, 1);
  l.point_at = apply(m, l.point_at, 1);
  l.axis1 = apply(m, l.axis1, 0);
  l.axis2 = apply(m, l.axis2, 0);
}

namespace {

// Light keywords thrifty reads past: flags and one-value settings of the shadow and media computation.
bool ignored_light_word(std::string_view w) {
  for (std::string_view k : {"adaptive", "jitter", "circular", "orient", "area_illumination", "shadowless",
                             "media_interaction", "media_attenuation", "parallel", "radius", "falloff", "tightness"})
    if (w == k) return true;
  return false;
}

}  // namespace

namespace {

PendingLight read_light_body(Evaluator& ev, Cursor& c, const Item& word) {
  PendingLight l;
  l.where = ev.location(word);
  l.position = read_vector(ev, c, "the light's location");
  l.point_at = l.position + glm::dvec3(0, -1, 0);
  read_comma(c);
  Item colour = need_item(ev, c, "the light's colour");
  l.colour = ev.vector(colour, "(a colour) for the light");
  while (std::optional<Item> item = c.next()) {
    std::string_view w = word_of(*item);
    if (w == "translate") {
      transform_light(l, translate_matrix(glm::vec3(read_vector(ev, c, "the translation"))));
    } else if (w == "rotate") {
      transform_light(l, rotate_matrix(glm::vec3(read_vector(ev, c, "the rotation (degrees about x, y, z)"))));
    } else if (w == "scale") {
      transform_light(l, scale_matrix(glm::vec3(read_vector(ev, c, "the scale"))));
    } else if (w == "cylinder" || is_name(*item, "spotlight")) {
      l.kind = PendingLight::Kind::spot;
    } else if (is_name(*item, "point_at")) {
      l.point_at = read_vector(ev, c, "the point the spotlight aims at");
    } else if (is_name(*item, "fade_distance")) {
      l.fade_distance = read_number(ev, c, "the fade distance");
    } else if (is_name(*item, "fade_power")) {
      l.fade_power = read_number(ev, c, "the fade power");
    } else if (is_name(*item, "area_light")) {
      l.kind = PendingLight::Kind::area;
      l.axis1 = read_vector(ev, c, "the area light's first axis");
      read_comma(c);
      l.axis2 = read_vector(ev, c, "the area light's second axis");
      read_comma(c);
      read_number(ev, c, "the area light's first count");
      read_comma(c);
      read_number(ev, c, "the area light's second count");
    } else if (w == "photons" || w == "media") {  // caustics and media, which a diffuse solution has no use for
      ignore_block(ev, c, *item);
    } else if (is_name(*item, "looks_like") || is_name(*item, "projected_through")) {
      expect_block(ev, c, *item);
      ev.warn_once("looks_like", *item->node, item->context,
                   "'" + item->node->string() + "' is ignored: the light is its emitter (reported once)");
    } else if ((item->node->is(NodeKind::identifier) && ignored_light_word(item->node->string())) ||
               w == "radius" || w == "falloff" || w == "tightness") {  // words, so that `radius -90` is two items
      if (const Item* next = c.peek(); next && kind_of(*next->node) == ItemKind::expression &&
                                       !(next->node->is(NodeKind::identifier) && !ev.lookup(next->node->string())))
        c.next();
    } else if (item->node->is(NodeKind::identifier) && !ev.lookup(item->node->string())) {
      ev.fail(*item, "unknown light_source keyword '" + item->node->string() + "'");
    } else {
      misplaced(ev, *item, "in a light_source", "a light_source keyword");
    }
  }
  return l;
}

}  // namespace

PendingLight read_light_block(Evaluator& ev, Cursor& outer, const Item& word) {
  Cursor c(ev, expect_block(ev, outer, word));
  c.expand_declared("light_source");
  return read_light_body(ev, c, word);
}

PendingLight read_declared_light(Evaluator& ev, const BlockValue& light, const Item& at) {
  Cursor c(ev, Item{light.block, Context{light.file, light.chain}});
  return read_light_body(ev, c, at);
}

void read_light(Evaluator& ev, Cursor& outer, const Item& word, SceneBuilder& b) {
  b.lights.push_back(read_light_block(ev, outer, word));
}

void place_lights(Evaluator& ev, SceneBuilder& b) {
  const glm::dvec3 target = b.scene.camera ? glm::dvec3(b.scene.camera->look_at) : glm::dvec3(0.0);
  for (const PendingLight& l : b.lights) {
    const double d0 = std::max(glm::length(l.position - target), 1e-3);
    const double attenuation =
        l.fade_distance > 0 && l.fade_power > 0 ? 2.0 / (1.0 + std::pow(d0 / l.fade_distance, l.fade_power)) : 1.0;
    const glm::dvec3 intensity = std::numbers::pi * l.colour * d0 * d0 * attenuation;  // W/sr per channel
    const double r = kLightRadiusFraction * d0;
    ShapeResult shape;
    glm::dvec3 radiance;
    if (l.kind == PendingLight::Kind::area) {
      // Two rectangles back to back: the area light shines to both sides with the point light's intensity.
      const glm::dvec3 h1 = l.axis1 / 2.0, h2 = l.axis2 / 2.0;
      const double area = glm::length(glm::cross(l.axis1, l.axis2));
      std::vector<glm::vec3> q{glm::vec3(l.position - h1 - h2), glm::vec3(l.position + h1 - h2),
                               glm::vec3(l.position + h1 + h2), glm::vec3(l.position - h1 + h2)};
      shape = make_polygon(q);
      std::reverse(q.begin(), q.end());
      ShapeResult back = make_polygon(q);
      if (!shape.error && !back.error) {
        const auto n = std::uint32_t(shape.triangles.positions.size());
        for (glm::vec3 p : back.triangles.positions) shape.triangles.positions.push_back(p);
        for (std::uint32_t i : back.triangles.indices) shape.triangles.indices.push_back(i + n);
      }
      radiance = intensity / std::max(area, 1e-12);
    } else if (l.kind == PendingLight::Kind::spot) {
      shape = make_disc(glm::vec3(l.position), glm::vec3(l.point_at - l.position), float(r), 24);
      radiance = intensity / (std::numbers::pi * r * r);
      ev.warn_once("spotlight", l.where,
                   "a spotlight is an emitting disc facing point_at: its cone (radius, falloff, tightness) becomes "
                   "the disc's cosine falloff (reported once)");
    } else {
      shape = make_sphere(glm::vec3(l.position), float(r), 2);
      radiance = intensity / (std::numbers::pi * r * r);
    }
    if (shape.error) ev.fail(l.where, "this light_source cannot be made into an emitter: " + *shape.error);
    auto material = std::make_shared<MaterialValue>();
    material->material.name = "light_source";
    material->material.diffuse = glm::vec3(0.0f);
    material->material.emission = glm::vec3(glm::clamp(radiance, glm::dvec3(0.0), glm::dvec3(1e30)));
    material->material.where = l.where;
    ObjectValue object;
    object.meshes.push_back({std::move(shape.triangles), material, false, "light_source", l.where});
    add_object(ev, b, object);
  }
}

// Everything placed so far but the planes, and the camera: the box the planes and the sky are sized by.
static void scene_bounds(const SceneBuilder& b, glm::dvec3& lo, glm::dvec3& hi) {
  lo = glm::dvec3(1e300);
  hi = glm::dvec3(-1e300);
  auto grow = [&](glm::dvec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  for (std::size_t i = 0; i < b.scene.meshes.size(); ++i) {
    if (std::find(b.planes.begin(), b.planes.end(), i) != b.planes.end()) continue;
    for (const glm::vec3& p : b.scene.meshes[i].positions) grow(glm::dvec3(p));
  }
  if (b.scene.camera) grow(glm::dvec3(b.scene.camera->location));
  if (lo.x > hi.x) lo = hi = glm::dvec3(0.0);
}

void read_sky_sphere(Evaluator& ev, Cursor& outer, const Item& word, SceneBuilder& b) {
  Cursor c(ev, expect_block(ev, outer, word));
  c.expand_declared("sky_sphere");
  TextureValue t;
  bool pigment = false;
  while (std::optional<Item> item = c.next()) {
    if (word_of(*item) == "pigment") pigment = true;
    if (kind_of(*item->node) == ItemKind::expression) {  // a declared sky (skies.inc declares them as pigments)
      Value v = ev.evaluate(*item);
      const PigmentRef* p = std::get_if<PigmentRef>(&v);
      if (!p) ev.fail(*item, "expected a pigment in a sky_sphere, found " + type_name(v));
      t.pigment = **p;
      pigment = true;
      continue;
    }
    if (!read_texture_item(ev, c, *item, t)) misplaced(ev, *item, "in a sky_sphere", "pigment");
  }
  b.sky_colour = pigment ? t.pigment.colour.rgb : glm::dvec3(0.0);
  b.sky_where = ev.location(word);
}

// POV-Ray's sky_sphere shows its pigment wherever a ray leaves the scene: here a dome of radiance = the pigment
// colour (a pixel shows it as it is), 40 scene radii round the scene's centre, facing in; it also lights the scene,
// as POV-Ray's sky does in a radiosity render.
void place_sky(Evaluator& ev, SceneBuilder& b) {
  if (!b.sky_colour) return;
  glm::dvec3 lo, hi;
  scene_bounds(b, lo, hi);
  const double radius = 40.0 * std::max(glm::length(hi - lo) / 2.0, 1.0);
  ShapeResult dome = make_sphere(glm::vec3((lo + hi) / 2.0), float(radius), 3);
  for (std::size_t i = 0; i + 2 < dome.triangles.indices.size(); i += 3)
    std::swap(dome.triangles.indices[i + 1], dome.triangles.indices[i + 2]);
  auto material = std::make_shared<MaterialValue>();
  material->material.name = "sky_sphere";
  material->material.diffuse = glm::vec3(0.0f);
  material->material.emission = glm::vec3(glm::clamp(*b.sky_colour, glm::dvec3(0.0), glm::dvec3(1e30)));
  material->material.where = b.sky_where;
  ObjectValue object;
  object.meshes.push_back({std::move(dome.triangles), material, false, "sky_sphere", b.sky_where});
  add_object(ev, b, object);
}

// A plane was made as a unit square around its point nearest the origin; transforms kept it a square in the
// plane. Here it becomes a square centred where the scene's centre projects onto it, 20 times the scene's
// radius across each way, with its front unchanged.
void size_planes(Evaluator& ev, SceneBuilder& b) {
  if (b.planes.empty()) return;
  glm::dvec3 lo, hi;
  scene_bounds(b, lo, hi);
  const glm::dvec3 centre = (lo + hi) / 2.0;
  const double half = 20.0 * std::max(glm::length(hi - lo) / 2.0, 1.0);
  for (std::uint32_t index : b.planes) {
    scene::Mesh& m = b.scene.meshes[index];
    const glm::dvec3 a(m.positions[m.indices[0]]), p1(m.positions[m.indices[1]]), p2(m.positions[m.indices[2]]);
    const glm::dvec3 n = glm::normalize(glm::cross(p1 - a, p2 - a));
    const glm::dvec3 q = centre - glm::dot(centre - a, n) * n;
    const glm::dvec3 u = half * glm::normalize(p1 - a - glm::dot(p1 - a, n) * n);
    const glm::dvec3 v = glm::cross(n, u);  // cross(u, v) = n |u|^2: the front stays
    m.positions = {glm::vec3(q - u - v), glm::vec3(q + u - v), glm::vec3(q + u + v), glm::vec3(q - u + v)};
    m.indices = {0, 1, 2, 0, 2, 3};
    check_power(ev, b, m, m.where);
  }
}

}  // namespace thrifty::lang
