// POV-Ray's appearance: pigment, finish, texture, #default, and what a diffuse renderer makes of them. The diffuse
// reflectance is the pigment colour times `finish { diffuse }`; `emission` (and, in a POV-Ray 3.6 radiosity scene,
// `ambient`) times the pigment is emitted radiance. Everything a diffuse renderer cannot show is accepted and
// ignored with one warning per kind.
#include <algorithm>
#include <cstdio>
#include <optional>

#include <glm/matrix.hpp>

#include "lang/image_file.h"
#include "lang/shapes.h"

#include "lang/statements.h"

namespace thrifty::lang {
namespace {

// Finish keywords that change only what a diffuse renderer cannot show (highlights, mirrors, iridescence).
bool ignored_finish_word(std::string_view w) {
  for (std::string_view k : {"specular", "phong", "phong_size", "roughness", "metallic", "brilliance", "crand",
                             "conserve_energy", "reflection", "irid", "reflection_exponent", "subsurface",
                             "fresnel", "albedo", "use_alpha"})
    if (w == k) return true;
  return false;
}

// Pattern names: a pigment with one is shown as the mean of the colours it lists (texture detail is not yet shown).
bool pattern_word(std::string_view w) {
  for (std::string_view k : {"checker", "hexagon", "brick", "gradient", "bozo", "spotted", "wood", "marble", "agate",
                             "granite", "leopard", "onion", "radial", "ripples", "waves", "wrinkles", "bumps",
                             "dents", "crackle", "cells", "spiral1", "spiral2", "mandel", "julia", "quilted",
                             "spherical", "cylindrical", "planar", "boxed", "tiling", "pavement", "square",
                             "triangular", "image_map", "image_pattern", "function", "pigment_pattern", "facets",
                             "average", "object", "slope", "aoi", "density_file", "magnet", "wrinkles"})
    if (w == k) return true;
  return false;
}

// The patterns followed by an argument of their own (a direction, a count, a block).
bool pattern_takes_argument(std::string_view name) {
  return name == "gradient" || name == "spiral1" || name == "spiral2" || name == "mandel" || name == "julia" ||
         name == "tiling" || name == "image_map" || name == "image_pattern" || name == "function" ||
         name == "pigment_pattern" || name == "object" || name == "density_file" || name == "slope";
}

std::string name_of(const Item& item) {
  if (kind_of(*item.node) == ItemKind::word) return std::string(word_of(item));
  if (item.node->is(NodeKind::identifier)) return item.node->string();
  return {};
}

bool is_name(const Item& item, std::string_view w) { return name_of(item) == w; }

// Skips the values after an ignored keyword: blocks and expressions, up to the next keyword or undeclared name.
void skip_values(Evaluator& ev, Cursor& c) {
  while (const Item* next = c.peek()) {
    const ItemKind k = kind_of(*next->node);
    if (k == ItemKind::word || k == ItemKind::bracket) return;
    if (k == ItemKind::expression && next->node->is(NodeKind::identifier) && !ev.lookup(next->node->string()))
      return;
    c.next();
  }
}

ColourValue colour_of(Evaluator& ev, const Item& item, const Value& v, std::string_view what) {
  if (const double* d = std::get_if<double>(&v)) return ColourValue{glm::dvec3(*d)};
  if (const glm::dvec3* w = std::get_if<glm::dvec3>(&v)) return ColourValue{*w};
  if (const ColourValue* c = std::get_if<ColourValue>(&v)) return *c;
  if (const PigmentRef* p = std::get_if<PigmentRef>(&v)) return (*p)->colour;
  ev.fail(item, "expected a colour " + std::string(what) + ", found " + type_name(v));
}

// The colours of a colour_map / pigment_map: `[value colour]` or `[value pigment]` entries (or the old
// `[v1, v2 colour1 colour2]`), or a declared map, which thrifty's includes declare as a pigment of its mean;
// numbers are the entries' places, the rest colours.
// With `values`, each colour's place in the map goes there too (a declared map's one colour at 0).
void map_colours(Evaluator& ev, const Item& block, std::vector<ColourValue>& out, std::vector<double>* values) {
  Cursor c(ev, block);
  while (std::optional<Item> entry = c.next()) {
    if (entry->node->is(NodeKind::identifier) && !ev.lookup(entry->node->string())) {
      skip_values(ev, c);  // a map's own settings (blend_mode 2 blend_gamma 2.5): not needed for its mean
      continue;
    }
    if (kind_of(*entry->node) == ItemKind::expression) {  // a declared map (woodmaps.inc declares them as pigments)
      const Value v = ev.evaluate(*entry);
      const PigmentRef* map = std::get_if<PigmentRef>(&v);
      if (values && map && !(*map)->map.empty()) {  // a map the scene declared: its entries
        for (const scene::ColourMapEntry& e : (*map)->map) {
          out.push_back(ColourValue{glm::dvec3(e.colour)});
          values->push_back(e.value);
        }
        continue;
      }
      out.push_back(colour_of(ev, *entry, v, "in a map"));
      if (values) values->push_back(0.0);
      continue;
    }
    if (kind_of(*entry->node) != ItemKind::bracket) misplaced(ev, *entry, "in a map", "'[value colour]' entries");
    Cursor e(ev, *entry);
    std::vector<double> places;  // the entry's numbers: `[v colour]`, or the old `[v1, v2 colour1 colour2]`
    std::size_t colours = 0;
    auto place = [&] {
      if (!values) return;
      values->push_back(places.empty() ? 0.0 : places[std::min(colours, places.size() - 1)]);
      ++colours;
    };
    while (std::optional<Item> item = e.next()) {
      if (kind_of(*item->node) == ItemKind::comma || kind_of(*item->node) == ItemKind::block) continue;
      if (word_of(*item) == "pigment") {
        out.push_back(read_pigment_block(ev, *item, expect_block(ev, e, *item))->colour);
        place();
        continue;
      }
      const std::string name = name_of(*item);
      if (name == "color_map" || name == "colour_map" || name == "pigment_map") {  // a pattern's own map
        if (!values) {  // for the mean alone: every colour of the inner map counts, as before textures were drawn
          map_colours(ev, expect_block(ev, e, *item), out, nullptr);
          continue;
        }
        std::vector<ColourValue> inner;
        map_colours(ev, expect_block(ev, e, *item), inner, nullptr);
        ColourValue mean{glm::dvec3(inner.empty() ? 0.5 : 0.0)};  // an entry's own pattern: its mean, here
        for (const ColourValue& l : inner) mean.rgb += l.rgb / double(inner.size());
        out.push_back(mean);
        place();
        continue;
      }
      if (kind_of(*item->node) == ItemKind::word) {  // a pattern's transform: scale, rotate, ...
        if (e.peek() && kind_of(*e.peek()->node) != ItemKind::word) e.next();
        continue;
      }
      // A pattern written in the entry (`[0.5 gradient z color_map { ... }]`) and its modifiers: not shown.
      if (item->node->is(NodeKind::identifier) && !ev.lookup(item->node->string())) continue;
      if (item->node->is(NodeKind::function_literal)) continue;
      Value v = ev.evaluate(*item);
      if (std::holds_alternative<double>(v) && !item->node->is(NodeKind::colour_expression)) {
        if (colours == 0) places.push_back(std::get<double>(v));
        continue;
      }
      out.push_back(colour_of(ev, *item, v, "in a map entry"));
      place();
    }
  }
}

// Pattern modifiers: they change detail thrifty does not show, with or without a pattern in the same block.
bool pattern_modifier(std::string_view w) {
  for (std::string_view k : {"turbulence", "octaves", "omega", "lambda", "frequency", "phase", "ramp_wave",
                             "triangle_wave", "sine_wave", "scallop_wave", "cubic_wave", "poly_wave",
                             "noise_generator", "warp", "agate_turb", "brick_size", "mortar", "form", "metric",
                             "offset", "solid", "orientation", "dist_exp", "major_radius", "exponent", "interpolate",
                             "map_type", "once", "use_index", "use_color", "use_colour", "uv_mapping"})
    if (w == k) return true;
  return false;
}

// The patterns thrifty draws (lang/scene/texture.h), by POV-Ray name; the others show their mean colour.
std::optional<scene::Pattern> drawn_pattern(std::string_view name) {
  using P = scene::Pattern;
  static const std::pair<std::string_view, P> kDrawn[] = {
      {"checker", P::checker}, {"hexagon", P::hexagon}, {"brick", P::brick},   {"gradient", P::gradient},
      {"bozo", P::bozo},       {"spotted", P::spotted}, {"wood", P::wood},     {"onion", P::onion},
      {"marble", P::marble},   {"leopard", P::leopard}, {"granite", P::granite}, {"agate", P::agate},
      {"radial", P::radial},   {"ripples", P::ripples}, {"waves", P::waves},   {"crackle", P::crackle}};
  for (const auto& [n, k] : kDrawn)
    if (n == name) return k;
  return std::nullopt;
}

// The modifiers of the patterns thrifty draws, read into `drawn`: true if `name` was one. (The transforms are
// read by the callers: a pigment's and a texture's move different things.)
bool read_drawn_modifier(Evaluator& ev, Cursor& c, const std::string& name, scene::Texture& drawn) {
  if (name == "turbulence") {
    Item v = need_item(ev, c, "the turbulence");
    drawn.turbulence = glm::vec3(ev.vector(v, "after 'turbulence'"));
  } else if (name == "octaves" || name == "omega" || name == "lambda" || name == "mortar" || name == "frequency" ||
             name == "phase") {
    const double d = read_number(ev, c, "the " + name);
    if (name == "octaves") drawn.octaves = std::clamp(static_cast<int>(d), 1, 10);
    if (name == "omega") drawn.omega = static_cast<float>(d);
    if (name == "lambda") drawn.lambda = static_cast<float>(d);
    if (name == "mortar") drawn.mortar = static_cast<float>(d);
    if (name == "frequency") drawn.frequency = static_cast<float>(d);
    if (name == "phase") drawn.phase = static_cast<float>(d);
  } else if (name == "brick_size") {
    Item v = need_item(ev, c, "the brick size");
    drawn.brick_size = glm::vec3(ev.vector(v, "after 'brick_size'"));
  } else if (name == "form") {
    Item v = need_item(ev, c, "crackle's form");
    drawn.form = glm::vec3(ev.vector(v, "after 'form'"));
  } else if (name == "solid") {
    drawn.solid = true;
  } else {
    return false;
  }
  return true;
}

// How many listed colours a cell pattern takes (0: the pattern reads a colour map).
std::size_t cell_colours(scene::Pattern kind) {
  return kind == scene::Pattern::checker ? 2 : kind == scene::Pattern::hexagon ? 3 : kind == scene::Pattern::brick ? 2 : 0;
}

// POV-Ray's default colours of the cell patterns: checker blue and green, hexagon blue, green and red; brick
// thrifty's own (light grey mortar, brick red).
std::vector<glm::vec3> default_colours(scene::Pattern kind) {
  if (kind == scene::Pattern::checker) return {{0, 0, 1}, {0, 1, 0}};
  if (kind == scene::Pattern::hexagon) return {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  return {{0.8f, 0.8f, 0.8f}, {0.6f, 0.2f, 0.1f}};
}

// POV-Ray's image file types, written before the file name (3.7 also takes the name alone).
bool image_type_word(std::string_view w) {
  for (std::string_view k : {"gif", "tga", "iff", "ppm", "pgm", "png", "jpeg", "tiff", "sys", "exr", "hdr", "bmp"})
    if (w == k) return true;
  return false;
}

// image_map { [type] "file" [map_type N] [interpolate N] [once] [gamma G] ... }: reads the file into
// `drawn` (pattern image). False for the forms thrifty does not draw (an image made by a function), which then show
// their mean colour like the other patterns not drawn.
bool read_image_map(Evaluator& ev, const Item& word, const Item& block, scene::Texture& drawn) {
  Cursor c(ev, block);
  std::optional<Item> name_item;
  std::string name;
  ImageDecoding decoding;
  if (ev.version() < 3.7) decoding.kind = ImageDecoding::Kind::raw;
  while (std::optional<Item> item = c.next()) {
    const std::string key = name_of(*item);
    if (kind_of(*item->node) == ItemKind::comma) continue;
    if (item->node->is(NodeKind::function_literal) || key == "function") return false;
    if (!name_item && image_type_word(key) && !ev.lookup(key)) continue;
    if (key == "map_type") {
      Item v = need_item(ev, c, "the map type");
      const double d = ev.number(v, "after 'map_type'");
      if (d == 0) drawn.mapping = scene::ImageMapping::planar;
      else if (d == 1) drawn.mapping = scene::ImageMapping::spherical;
      else if (d == 2) drawn.mapping = scene::ImageMapping::cylindrical;
      else if (d == 5 || d == 7)
        ev.warn_once("map_type", *v.node, v.context,
                     "map_type " + number_text(d) + " is not drawn yet: the image is mapped as map_type 0 (planar) "
                     "(reported once)");
      else
        ev.fail(v, "map_type must be 0 (planar), 1 (spherical), 2 (cylindrical), 5 (torus) or 7 (angular), not " +
                       number_text(d));
      continue;
    }
    if (key == "interpolate") {
      Item v = need_item(ev, c, "the interpolation");
      const double d = ev.number(v, "after 'interpolate'");
      if (d != 0 && d != 2 && d != 3 && d != 4)
        ev.fail(v, "interpolate must be 2 (bilinear), 3 (bicubic) or 4 (normalized distance), not " + number_text(d));
      drawn.interpolate = d != 0;  // 3 and 4 are drawn bilinear
      continue;
    }
    if (key == "once") {
      drawn.once = true;
      continue;
    }
    if (word_of(*item).starts_with("gamma")) {  // `gamma srgb`, one word of the grammar: decoded as sRGB
      decoding.kind = ImageDecoding::Kind::srgb;
      continue;
    }
    if (key == "gamma") {
      const double g = read_number(ev, c, "the image's gamma");
      if (!(g > 0) || g > 100) ev.fail(block, "an image's gamma must be positive (and at most 100), not " + number_text(g));
      decoding.kind = ImageDecoding::Kind::power;
      decoding.gamma = static_cast<float>(g);
      continue;
    }
    if (item->node->is(NodeKind::colour_item)) {  // `transmit 5, 1` read as a bare colour item: dropped
      ev.warn_once("filter", *item->node, item->context,
                   "filter and transmit are dropped: thrifty draws opaque surfaces (reported once)");
      continue;
    }
    if (key == "filter" || key == "transmit") {  // `filter all 0.5`, `transmit 3, 0.8`: dropped
      ev.warn_once("filter", *item->node, item->context,
                   "filter and transmit are dropped: thrifty draws opaque surfaces (reported once)");
      if (const Item* next = c.peek(); next && name_of(*next) == "all") c.next();
      skip_values(ev, c);
      continue;
    }
    if (key == "premultiplied" || key == "use_color" || key == "use_colour" || key == "use_index" ||
        key == "use_alpha" || key == "repeat" || key == "offset" || key == "alpha") {
      skip_values(ev, c);
      continue;
    }
    if (!name_item && kind_of(*item->node) == ItemKind::expression &&
        !(item->node->is(NodeKind::identifier) && !ev.lookup(key))) {
      name = ev.string(*item, "(the image file's name)");
      name_item = *item;
      continue;
    }
    if (name_item && kind_of(*item->node) == ItemKind::expression && !item->node->is(NodeKind::identifier))
      continue;  // the values of settings read past (`transmit 5, 1`)
    if (item->node->is(NodeKind::identifier) && !key.empty()) {
      ev.warn_once("image_map " + key, *item->node, item->context,
                   "'" + key + "' in an image_map is ignored (reported once)");
      skip_values(ev, c);
      continue;
    }
    misplaced(ev, *item, "in an image_map", "the image file's name, map_type, interpolate, once or gamma");
  }
  if (!name_item) ev.fail(word, "an image_map needs the image file's name, e.g. image_map { png \"wall.png\" }");
  std::optional<std::string> path = ev.find_file(name, name_item->context);
  if (!path)
    ev.fail(*name_item, "cannot find image file '" + name + "' (searched the scene file's folder" +
                            (ev.options.include_dirs.empty() ? ")" : " and the -I folders)"));
  const std::string key = *path + (decoding.kind == ImageDecoding::Kind::automatic ? " auto"
                                   : decoding.kind == ImageDecoding::Kind::srgb   ? " srgb"
                                   : decoding.kind == ImageDecoding::Kind::raw    ? " raw"
                                                                                 : " " + number_text(decoding.gamma));
  std::shared_ptr<const scene::TextureImage>& cached = ev.pov.images[key];
  if (!cached) {
    ImageFileResult file = read_image_file(*path, decoding);
    if (!file.image) ev.fail(*name_item, "cannot read image file '" + *path + "': " + file.error);
    if (file.had_alpha)
      ev.warn_once("image alpha", *name_item->node, name_item->context,
                   "the image's alpha channel is dropped: thrifty draws opaque surfaces (reported once)");
    cached = file.image;
  }
  drawn.image = cached;
  return true;
}

}  // namespace

PigmentRef read_map_block(Evaluator& ev, const Item& word, const Item& block) {
  EvalLevel level(ev, word);
  std::vector<ColourValue> listed;
  std::vector<double> places;
  map_colours(ev, block, listed, &places);
  auto p = std::make_shared<PigmentValue>();
  p->colour = ColourValue{glm::dvec3(listed.empty() ? 0.5 : 0.0)};
  for (const ColourValue& l : listed) p->colour.rgb += l.rgb / double(listed.size());
  for (std::size_t i = 0; i < listed.size(); ++i)
    p->map.push_back({static_cast<float>(places[i]), glm::vec3(listed[i].rgb)});
  return p;
}

PigmentRef read_pigment_block(Evaluator& ev, const Item& word, const Item& block) {
  EvalLevel level(ev, word);
  Cursor c(ev, block);
  auto p = std::make_shared<PigmentValue>(ev.pov.default_texture.pigment);
  p->name.clear();
  std::string pattern;
  std::vector<ColourValue> listed;
  std::vector<double> places;  // per listed colour from a map: its place in the map
  scene::Texture drawn;        // the pattern's settings, if it is one thrifty draws
  glm::mat4 moved(1.0f);       // the block's transforms, in written order: pigment space from pattern space
  bool transformed = false;
  bool first = true;
  while (std::optional<Item> item = c.next()) {
    const std::string name = name_of(*item);
    const bool leading = first;
    first = false;
    if (pattern_word(name)) {
      pattern = name;
      if (name == "image_map" && c.peek() && kind_of(*c.peek()->node) == ItemKind::block) {
        Item b = *c.next();
        drawn.image = nullptr;
        if (!read_image_map(ev, *item, b, drawn)) drawn.image = nullptr;
      } else if (name == "gradient" && c.peek()) {
        Item v = *c.next();
        drawn.direction = glm::vec3(ev.vector(v, "after 'gradient'"));
      } else if (pattern_takes_argument(name) && c.peek()) {
        c.next();  // its direction, count or block
      }
      continue;
    }
    if (item->node->is(NodeKind::function_literal)) {  // a function pattern
      pattern = "function";
      continue;
    }
    if (item->node->is(NodeKind::colour_item)) {
      // POV-Ray's bare colour items: `pigment { red 0.5 green 0.2 }` (from black), `White filter 0.5`.
      if (leading) p->colour = ColourValue{};
      const std::string_view part = item->node->children[0]->string_view();
      Item value{item->node->children[1].get(), item->context};
      const double d = ev.number(value, "after '" + std::string(part) + "'");
      if (!pattern.empty()) continue;
      if (part == "filter") p->colour.filter = d;
      else if (part == "transmit") p->colour.transmit = d;
      else p->colour.rgb[part == "red" ? 0 : part == "green" ? 1 : 2] = d;
      continue;
    }
    if (name == "quick_color" || name == "quick_colour") {  // POV-Ray's preview colour: not needed
      need_item(ev, c, "the quick colour");
      while (c.peek() && c.peek()->node->is(NodeKind::colour_item)) c.next();
      continue;
    }
    if (name == "color_map" || name == "colour_map" || name == "pigment_map") {
      places.resize(listed.size(), 0.0);
      map_colours(ev, expect_block(ev, c, *item), listed, &places);
      continue;
    }
    if (name == "scale" || name == "rotate" || name == "translate") {
      // They move the pattern (and a declared pigment's pattern this block starts from).
      Item v = need_item(ev, c, "the value after '" + name + "'");
      const glm::vec3 a(ev.vector(v, "after '" + name + "'"));
      if (name == "scale" && (a.x == 0 || a.y == 0 || a.z == 0)) ev.fail(v, "a pattern's scale cannot be zero");
      moved = (name == "scale" ? scale_matrix(a) : name == "rotate" ? rotate_matrix(a) : translate_matrix(a)) * moved;
      transformed = true;
      continue;
    }
    // The modifiers of the patterns thrifty draws.
    if (read_drawn_modifier(ev, c, name, drawn)) continue;
    if (kind_of(*item->node) == ItemKind::word) {
      // Other transforms (matrix, transform) move the pattern too: not followed.
      if (c.peek() && kind_of(*c.peek()->node) != ItemKind::word) c.next();
      continue;
    }
    if (kind_of(*item->node) == ItemKind::expression && !(item->node->is(NodeKind::identifier) &&
                                                          !ev.lookup(item->node->string()))) {
      Value v = ev.evaluate(*item);
      if (const PigmentRef* base = std::get_if<PigmentRef>(&v); base && leading) {
        *p = **base;
        continue;
      }
      if (!pattern.empty() || !leading) {
        if (!std::holds_alternative<double>(v)) listed.push_back(colour_of(ev, *item, v, "in a pigment"));
        continue;
      }
      p->colour = colour_of(ev, *item, v, "in a pigment");
      if (item->node->is(NodeKind::identifier)) p->name = item->node->string();
      continue;
    }
    if (kind_of(*item->node) == ItemKind::block || kind_of(*item->node) == ItemKind::comma) continue;
    // Other pattern modifiers (warp { }, ramp_wave, ...): they change detail thrifty does not follow.
    if ((!pattern.empty() || pattern_modifier(name)) && item->node->is(NodeKind::identifier)) {
      skip_values(ev, c);
      continue;
    }
    misplaced(ev, *item, "in a pigment", "a colour, a declared pigment or a pattern");
  }
  if (!pattern.empty()) {
    std::optional<scene::Pattern> kind = drawn_pattern(pattern);
    if (pattern == "image_map" && drawn.image) kind = scene::Pattern::image;
    if (!kind)
      ev.warn_once("pattern " + pattern, *word.node, word.context,
                   "pigment pattern '" + pattern + "' is not drawn yet: it shows the mean of the colours it lists "
                   "(reported once per pattern)");
    std::vector<glm::vec3> colours;
    for (const ColourValue& l : listed) colours.push_back(glm::vec3(l.rgb));
    ColourValue mean{glm::dvec3(listed.empty() ? 0.5 : 0.0)};
    for (const ColourValue& l : listed) {
      mean.rgb += l.rgb / double(listed.size());
      mean.filter += l.filter / double(listed.size());
      mean.transmit += l.transmit / double(listed.size());
    }
    p->pattern = nullptr;
    if (kind) {
      drawn.pattern = *kind;
      const std::size_t cells = cell_colours(*kind);
      if (cells > 0) {
        // POV-Ray's default colours where fewer are listed; the mean is then of the colours drawn.
        const std::vector<glm::vec3> defaults = default_colours(*kind);
        for (std::size_t i = colours.size(); i < cells; ++i) colours.push_back(defaults[i]);
        colours.resize(cells);
        drawn.colours = colours;
        if (listed.size() != cells) {
          mean = ColourValue{};
          for (const glm::vec3& k : colours) mean.rgb += glm::dvec3(k) / double(cells);
        }
      } else {
        places.resize(listed.size(), 0.0);
        for (std::size_t i = 0; i < listed.size(); ++i)
          drawn.map.push_back({static_cast<float>(places[i]), colours[i]});
        std::stable_sort(drawn.map.begin(), drawn.map.end(),
                         [](const scene::ColourMapEntry& a, const scene::ColourMapEntry& b) { return a.value < b.value; });
      }
      drawn.pattern_from_world = glm::inverse(moved);
      p->pattern = std::make_shared<const scene::Texture>(drawn);
      if (*kind == scene::Pattern::image) mean = ColourValue{glm::dvec3(drawn.image->mean)};
    }
    p->colour = mean;
  } else if (p->pattern && transformed) {  // a declared patterned pigment, moved here
    auto t = std::make_shared<scene::Texture>(*p->pattern);
    t->pattern_from_world = t->pattern_from_world * glm::inverse(moved);
    p->pattern = t;
  }
  return p;
}

FinishRef read_finish_block(Evaluator& ev, const Item& word, const Item& block) {
  EvalLevel level(ev, word);
  Cursor c(ev, block);
  auto f = std::make_shared<FinishValue>(ev.pov.default_texture.finish);
  f->name.clear();
  if (const Item* first = c.peek(); first && kind_of(*first->node) == ItemKind::expression &&
                                    !(first->node->is(NodeKind::identifier) && !ev.lookup(first->node->string()))) {
    Item item = *c.next();
    Value v = ev.evaluate(item);
    const FinishRef* base = std::get_if<FinishRef>(&v);
    if (!base) ev.fail(item, "expected a declared finish, found " + type_name(v));
    *f = **base;
  }
  while (std::optional<Item> item = c.next()) {
    const std::string name = name_of(*item);
    if (name == "diffuse") {
      if (const Item* next = c.peek(); next && is_name(*next, "albedo")) c.next();
      f->diffuse = read_number(ev, c, "the finish's diffuse");
      if (const Item* next = c.peek(); next && kind_of(*next->node) == ItemKind::comma) {
        c.next();
        read_number(ev, c, "the finish's back-side diffuse");
      }
    } else if (name == "ambient" || name == "emission") {
      Item value = need_item(ev, c, "the " + name + " colour");
      const glm::dvec3 v = colour_of(ev, value, ev.evaluate(value), "after '" + name + "'").rgb;
      if (name == "ambient") {
        f->ambient = v;
        f->ambient_written = true;
      } else {
        f->emission = v;
      }
    } else if (ignored_finish_word(name)) {
      if (name != "albedo")
        ev.warn_once(name, *item->node, item->context,
                     "'" + name + "' is ignored: thrifty shows diffuse reflection only (reported once)");
      skip_values(ev, c);
    } else if (item->node->is(NodeKind::identifier) && !ev.lookup(name)) {
      ev.fail(*item, "unknown finish keyword '" + name + "' (thrifty reads diffuse, ambient and emission, and " +
                         "ignores the highlight and mirror keywords)");
    } else {
      misplaced(ev, *item, "in a finish", "diffuse, ambient, emission or a finish keyword");
    }
  }
  return f;
}

namespace {

// What a texture block says of its pattern when it chooses between whole textures: the pattern's name, its
// settings (in a scene::Texture without colours), its transforms, and the textures with their places in the map.
struct TexturePattern {
  std::string name;
  scene::Texture drawn;
  glm::mat4 moved{1.0f};  ///< the block's transforms after the pattern, in written order
  std::vector<TextureRef> layers;
  std::vector<double> places;
};

// texture_map { [value texture { ... }] [value DeclaredTexture] [value pigment { ... } finish { ... }] ... }:
// each entry's texture and place (the old form `[v1, v2 A B]` gives A the place v1 and B the place v2). An
// entry's pigment and finish written bare are a texture's body, from the #default texture or a declared one.
void read_texture_map(Evaluator& ev, const Item& block, TexturePattern& tp) {
  Cursor map(ev, block);
  while (std::optional<Item> entry = map.next()) {
    if (kind_of(*entry->node) != ItemKind::bracket) misplaced(ev, *entry, "in a texture_map", "'[value texture]' entries");
    Cursor e(ev, *entry);
    std::vector<double> numbers;
    std::size_t textures = 0;
    std::optional<TextureValue> body;
    auto add = [&](TextureRef layer) {
      tp.layers.push_back(std::move(layer));
      tp.places.push_back(numbers.empty() ? 0.0 : numbers[std::min(textures, numbers.size() - 1)]);
      ++textures;
    };
    while (std::optional<Item> part = e.next()) {
      if (kind_of(*part->node) == ItemKind::comma) continue;
      if (word_of(*part) == "texture") {
        add(read_texture_block(ev, *part, expect_block(ev, e, *part)));
        continue;
      }
      if (kind_of(*part->node) == ItemKind::word) {
        if (!body) body = ev.pov.default_texture;
        if (!read_texture_item(ev, e, *part, *body)) misplaced(ev, *part, "in a texture_map entry", "a texture");
        continue;
      }
      if (kind_of(*part->node) != ItemKind::expression) misplaced(ev, *part, "in a texture_map entry", "a texture");
      Value v = ev.evaluate(*part);
      if (const TextureRef* declared = std::get_if<TextureRef>(&v)) {
        if (body) add(std::make_shared<const TextureValue>(*body));
        body = **declared;
      } else if (const double* d = std::get_if<double>(&v); d && textures == 0 && !body) {
        numbers.push_back(*d);
      } else {
        ev.fail(*part, "expected a texture in a texture_map entry, found " + type_name(v));
      }
    }
    if (body) add(std::make_shared<const TextureValue>(*body));
  }
}

// The pattern's own settings and transforms inside a texture block: true if `item` was one.
bool read_texture_pattern_item(Evaluator& ev, Cursor& c, const Item& item, const std::string& name,
                               TexturePattern& tp) {
  if (name == "scale" || name == "rotate" || name == "translate") {
    Item v = need_item(ev, c, "the value after '" + name + "'");
    const glm::vec3 a(ev.vector(v, "after '" + name + "'"));
    if (name == "scale" && (a.x == 0 || a.y == 0 || a.z == 0)) ev.fail(v, "a pattern's scale cannot be zero");
    tp.moved = (name == "scale" ? scale_matrix(a) : name == "rotate" ? rotate_matrix(a) : translate_matrix(a)) * tp.moved;
    return true;
  }
  (void)item;
  return read_drawn_modifier(ev, c, name, tp.drawn);
}

// The texture a block of whole textures makes: a patterned texture if thrifty draws the pattern, else (with one
// warning) its first texture, as before patterned textures were drawn.
void finish_texture_pattern(Evaluator& ev, const Item& word, TexturePattern& tp, TextureValue& t) {
  if (tp.name.empty()) {  // a texture written inside a texture without a pattern: that texture
    t = *tp.layers.front();
    return;
  }
  if (tp.layers.empty()) {
    if (!tp.name.empty())
      ev.warn_once("texture pattern", *word.node, word.context,
                   "the patterned texture ('" + tp.name + "' here) lists no texture: it shows the texture it starts "
                   "from (reported once)");
    return;
  }
  std::optional<scene::Pattern> kind = tp.name == "image_map" ? std::nullopt : drawn_pattern(tp.name);
  t = *tp.layers.front();
  t.name.clear();
  if (!kind) {
    ev.warn_once("texture pattern", *word.node, word.context,
                 "patterned textures ('" + tp.name + "' here) show their first texture: thrifty does not draw this "
                 "pattern of whole textures yet (reported once)");
    return;
  }
  // Cell patterns take one texture a cell: missing ones repeat the last, as missing colours take defaults.
  if (const std::size_t cells = cell_colours(*kind); cells > 0) {
    while (tp.layers.size() < cells) tp.layers.push_back(tp.layers.back());
    tp.layers.resize(cells);
    tp.places.assign(cells, 0.0);
  } else {  // a map: its entries by place (stable, so equal places keep their written order)
    std::vector<std::size_t> order(tp.layers.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tp.places[a] < tp.places[b]; });
    std::vector<TextureRef> layers;
    std::vector<double> places;
    for (std::size_t i : order) layers.push_back(tp.layers[i]), places.push_back(tp.places[i]);
    tp.layers = std::move(layers);
    tp.places = std::move(places);
  }
  tp.drawn.pattern = *kind;
  tp.drawn.pattern_from_world = glm::inverse(tp.moved);
  t.layout = std::make_shared<const scene::Texture>(tp.drawn);
  t.layers = tp.layers;
  t.layer_places = tp.places;
}

}  // namespace

TextureRef read_texture_block(Evaluator& ev, const Item& word, const Item& block) {
  EvalLevel level(ev, word);
  Cursor c(ev, block);
  auto t = std::make_shared<TextureValue>(ev.pov.default_texture);
  t->name.clear();
  if (const Item* first = c.peek(); first && kind_of(*first->node) == ItemKind::expression &&
                                    !first->node->is(NodeKind::function_literal) &&
                                    !(first->node->is(NodeKind::identifier) && !ev.lookup(first->node->string()))) {
    Item item = *c.next();
    Value v = ev.evaluate(item);
    const TextureRef* base = std::get_if<TextureRef>(&v);
    if (!base) ev.fail(item, "expected a declared texture, found " + type_name(v));
    *t = **base;
  }
  // A patterned texture (`texture { checker texture { A } texture { B } }`, `gradient x texture_map { ... }`)
  // chooses between whole textures at each point (finish_texture_pattern).
  TexturePattern tp;
  while (std::optional<Item> item = c.next()) {
    const std::string name = name_of(*item);
    if (kind_of(*item->node) != ItemKind::word && pattern_word(name)) {
      tp.name = name;
      if (name == "gradient" && c.peek()) {
        Item v = *c.next();
        tp.drawn.direction = glm::vec3(ev.vector(v, "after 'gradient'"));
      } else if (pattern_takes_argument(name) && c.peek()) {
        c.next();
      }
    } else if (item->node->is(NodeKind::function_literal)) {
      tp.name = "function";
    } else if (name == "texture") {
      TextureRef nested = read_texture_block(ev, *item, expect_block(ev, c, *item));
      tp.layers.push_back(nested);
      tp.places.push_back(0.0);
    } else if (name == "texture_map") {
      if (tp.name.empty()) tp.name = name;
      read_texture_map(ev, expect_block(ev, c, *item), tp);
    } else if (name == "material_map") {  // textures chosen by an image's colours: not drawn
      expect_block(ev, c, *item);
      tp.name = name;
    } else if (!tp.name.empty() && read_texture_pattern_item(ev, c, *item, name, tp)) {
      continue;
    } else if (!tp.name.empty() && item->node->is(NodeKind::identifier) && !ev.lookup(name)) {
      skip_values(ev, c);  // the pattern's other modifiers
    } else if (!tp.name.empty() && (kind_of(*item->node) == ItemKind::comma ||
                                    (kind_of(*item->node) == ItemKind::expression &&
                                     !item->node->is(NodeKind::identifier)))) {
      continue;  // a pattern's commas and numbers (checker's or brick's values)
    } else if (!read_texture_item(ev, c, *item, *t)) {
      misplaced(ev, *item, "in a texture", "pigment, finish or normal");
    }
  }
  if (!tp.name.empty() || !tp.layers.empty()) finish_texture_pattern(ev, word, tp, *t);
  return t;
}

bool read_texture_item(Evaluator& ev, Cursor& c, const Item& item, TextureValue& t) {
  std::string_view w = word_of(item);
  if (w == "pigment") {
    t.pigment = *read_pigment_block(ev, item, expect_block(ev, c, item));
  } else if (w == "finish") {
    t.finish = *read_finish_block(ev, item, expect_block(ev, c, item));
  } else if (w == "normal" || w == "interior" || w == "photons" || w == "media") {
    ignore_block(ev, c, item);
  } else if (w == "scale" || w == "rotate" || w == "translate") {
    // Moves the pattern of the pigment given so far (a later pigment is not moved, as in POV-Ray).
    Item v = need_item(ev, c, "the value after '" + std::string(w) + "'");
    const glm::vec3 a(ev.vector(v, "after '" + std::string(w) + "'"));
    if (!(w == "scale" && (a.x == 0 || a.y == 0 || a.z == 0))) {
      const glm::mat4 m = w == "scale" ? scale_matrix(a) : w == "rotate" ? rotate_matrix(a) : translate_matrix(a);
      if (t.pigment.pattern) {
        auto moved = std::make_shared<scene::Texture>(*t.pigment.pattern);
        moved->pattern_from_world = moved->pattern_from_world * glm::inverse(m);
        t.pigment.pattern = moved;
      }
      if (t.layout) {  // a declared patterned texture, moved here: its pattern and, through it, its layers
        auto moved = std::make_shared<scene::Texture>(*t.layout);
        moved->pattern_from_world = moved->pattern_from_world * glm::inverse(m);
        t.layout = moved;
      }
    }
  } else if (is_name(item, "uv_mapping")) {  // places texture detail, not shown yet
  } else {
    return false;
  }
  return true;
}

void ignore_block(Evaluator& ev, Cursor& c, const Item& word) {
  const std::string w(word_of(word));
  expect_block(ev, c, word);
  ev.warn_once(w, *word.node, word.context,
               "'" + w + "' is ignored: thrifty shows diffuse reflection and emission only (reported once)");
}

void read_default(Evaluator& ev, const Item& block) {
  Cursor c(ev, block);
  TextureValue& d = ev.pov.default_texture;
  while (std::optional<Item> item = c.next()) {
    if (word_of(*item) == "texture") {
      TextureRef t = read_texture_block(ev, *item, expect_block(ev, c, *item));
      d = *t;
    } else if (!read_texture_item(ev, c, *item, d)) {
      misplaced(ev, *item, "in #default", "pigment, finish, normal or texture");
    }
  }
  d.name.clear();
  ev.pov.default_set = true;
}

namespace {

// A patterned texture's material: each layer's own material, the mean of their reflectances and emissions for
// the solution, and the layers (their patterns, or one colour each) for the gathers.
MaterialRef layered_material(Evaluator& ev, const TextureValue& t, const scene::SourceLocation& where) {
  auto& cached = ev.pov.layered_materials[t.layout.get()];
  if (cached) return cached;
  auto m = std::make_shared<MaterialValue>();
  scene::Texture texture = *t.layout;
  glm::vec3 rho(0.0f), emission(0.0f);
  const float n = static_cast<float>(t.layers.size());
  for (std::size_t i = 0; i < t.layers.size(); ++i) {
    const MaterialRef layer = texture_material(ev, *t.layers[i], where);
    rho += layer->material.diffuse / n;
    emission += layer->material.emission / n;
    if (layer->texture) {
      texture.layers.push_back(*layer->texture);
    } else {  // one colour: the layer's material as it is
      scene::Texture plain;
      plain.pattern = scene::Pattern::plain;
      plain.colours = {layer->material.diffuse};
      plain.diffuse = 1.0f;
      plain.emission = layer->material.emission;
      texture.layers.push_back(std::move(plain));
    }
    texture.layer_values.push_back(static_cast<float>(i < t.layer_places.size() ? t.layer_places[i] : 0.0));
  }
  m->material.name = t.name;
  m->material.diffuse = rho;
  m->material.emission = emission;
  m->material.where = where;
  m->texture = std::make_shared<const scene::Texture>(std::move(texture));
  m->pattern = t.layout;
  cached = m;
  return cached;
}

}  // namespace

MaterialRef texture_material(Evaluator& ev, const TextureValue& t, const scene::SourceLocation& where) {
  if (t.layout && !t.layers.empty()) return layered_material(ev, t, where);
  const ColourValue& colour = t.pigment.colour;
  if (colour.filter != 0 || colour.transmit != 0)
    ev.warn_once("filter", where, "filter and transmit are dropped: thrifty draws opaque surfaces (reported once)");
  glm::dvec3 rho = colour.rgb * t.finish.diffuse;
  glm::dvec3 emits = t.finish.emission;  // emitted radiance = pigment colour * emits
  if (t.finish.ambient_written && (t.finish.ambient.x > 0 || t.finish.ambient.y > 0 || t.finish.ambient.z > 0)) {
    // POV-Ray 3.6 radiosity lets ambient surfaces light the scene; 3.7 has `emission` for that and ignores
    // ambient under radiosity; without radiosity ambient only imitates the indirect light thrifty computes.
    if (ev.pov.radiosity && ev.version() < 3.7) {
      emits += t.finish.ambient * ev.pov.ambient_light;
    } else {
      ev.warn_once("ambient", where,
                   "'ambient' is ignored: thrifty computes the indirect light it imitates (it is a light only in "
                   "a POV-Ray 3.6 radiosity scene; use 'emission') (reported once)");
    }
  }
  if (rho.x >= 1 || rho.y >= 1 || rho.z >= 1 || rho.x < 0 || rho.y < 0 || rho.z < 0) {
    ev.warn_once("reflectance", where,
                 "pigment colour times finish diffuse is " + vector_text(rho) +
                     ", outside [0, 1); clamped to [0, 0.999] (a surface cannot reflect more than it receives; "
                     "reported once)");
    rho = glm::clamp(rho, glm::dvec3(0.0), glm::dvec3(0.999));
  }
  const glm::dvec3 emission = glm::clamp(colour.rgb * emits, glm::dvec3(0.0), glm::dvec3(1e30));
  std::string name = t.name;
  if (name.empty()) name = t.pigment.name;
  char key[400];
  std::snprintf(key, sizeof key, "%a %a %a %a %a %a %p ", rho.x, rho.y, rho.z, emission.x, emission.y, emission.z,
                static_cast<const void*>(t.pigment.pattern.get()));
  auto& cached = ev.pov.materials[key + name];
  if (!cached) {
    auto m = std::make_shared<MaterialValue>();
    m->material.name = name;
    m->material.diffuse = glm::vec3(rho);
    m->material.emission = glm::vec3(emission);
    m->material.where = where;
    if (t.pigment.pattern) {  // the solution reflects the mean above; the gathers draw the pattern
      auto texture = std::make_shared<scene::Texture>(*t.pigment.pattern);
      texture->diffuse = static_cast<float>(t.finish.diffuse);
      texture->emission = glm::vec3(glm::max(emits, glm::dvec3(0.0)));
      m->texture = texture;
      m->pattern = t.pigment.pattern;
    }
    cached = m;
  }
  return cached;
}

}  // namespace thrifty::lang
