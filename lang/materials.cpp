// Materials: `material { [Name] diffuse rgb <r, g, b> emission rgb <r, g, b> }` or `material Name`.
#include "lang/statements.h"

namespace thrifty::lang {
namespace {

MaterialRef declared_material(Evaluator& ev, const Item& item) {
  Value v = ev.evaluate(item);
  if (const MaterialRef* m = std::get_if<MaterialRef>(&v)) return *m;
  ev.fail(item, "expected a material, found " + type_name(v));
}

glm::dvec3 read_colour(Evaluator& ev, Cursor& c, std::string_view word, Item& where) {
  where = need_item(ev, c, "the " + std::string(word) + " colour");
  return ev.vector(where, "(a colour) after '" + std::string(word) + "'");
}

}  // namespace

MaterialRef read_material(Evaluator& ev, Cursor& c, const Item& word) {
  Item next = need_item(ev, c, "the material");
  if (kind_of(*next.node) == ItemKind::block) return read_material_block(ev, word, next);
  return declared_material(ev, next);
}

MaterialRef read_material_block(Evaluator& ev, const Item& word, const Item& block) {
  EvalLevel level(ev, word);
  Cursor c(ev, block);
  auto m = std::make_shared<MaterialValue>();
  if (const Item* first = c.peek(); first && kind_of(*first->node) == ItemKind::expression) {
    *m = *declared_material(ev, *c.next());
  }
  m->material.where = ev.location(word);
  while (std::optional<Item> item = c.next()) {
    std::string_view w = word_of(*item);
    Item value;
    if (w == "diffuse") {
      glm::dvec3 rho = read_colour(ev, c, w, value);
      for (int i = 0; i < 3; ++i)
        if (!(rho[i] >= 0 && rho[i] < 1))
          ev.fail(value, "diffuse reflectance must be in [0, 1) in each channel, found " + vector_text(rho));
      m->material.diffuse = glm::vec3(rho);
    } else if (w == "emission") {
      glm::dvec3 e = read_colour(ev, c, w, value);
      for (int i = 0; i < 3; ++i)
        if (!(e[i] >= 0)) ev.fail(value, "emission must not be negative, found " + vector_text(e));
      // Exitance pi * L_e and its sums must stay finite in single precision (float overflows near 3.4e38).
      for (int i = 0; i < 3; ++i)
        if (!(e[i] <= 1e30)) ev.fail(value, "emission must be at most 1e30, found " + vector_text(e));
      m->material.emission = glm::vec3(e);
    } else if (w == "texture") {
      // POV-Ray's material { texture { ... } interior { ... } }: the texture's Lambertian material.
      TextureRef t = read_texture_block(ev, *item, expect_block(ev, c, *item));
      const scene::Material& from = texture_material(ev, *t, ev.location(*item))->material;
      m->material.diffuse = from.diffuse;
      m->material.emission = from.emission;
      if (m->material.name.empty()) m->material.name = from.name;
    } else if (w == "interior") {
      ignore_block(ev, c, *item);
    } else {
      misplaced(ev, *item, "in a material", "'diffuse', 'emission' or POV-Ray's 'texture'");
    }
  }
  return m;
}

}  // namespace thrifty::lang
