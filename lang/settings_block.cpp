// settings { group { key value ... } key value } and variant "name" { ... }: keys map to the dotted keys of
// lang/scene/settings.h; a value's type comes from what is written (number, boolean word, string, bare word).
#include "lang/statements.h"

namespace thrifty::lang {
namespace {

std::string setting_suggestion(const std::string& key) {
  std::string best;
  std::size_t best_distance = 3;
  for (const scene::SettingInfo& info : scene::setting_table()) {
    std::size_t d = edit_distance(key, info.key);
    if (d < best_distance) {
      best_distance = d;
      best = info.key;
    }
  }
  return best.empty() ? std::string() : "; did you mean '" + best + "'?";
}

// A key is a word or a bare name (not evaluated).
std::string key_of(Evaluator& ev, const Item& item) {
  if (kind_of(*item.node) == ItemKind::word) return std::string(word_of(item));
  if (item.node->is(NodeKind::identifier)) return item.node->string();
  const Node& n = *item.node;
  if (n.is(NodeKind::sum) && n.children.front()->is(NodeKind::identifier)) {
    std::string key = n.children.front()->string();
    std::string op = n.children[1]->string();
    ev.fail(item, "'" + key + " " + op + "' reads as a subtraction; put a signed value in parentheses: " + key +
                      " (" + op + "...)");
  }
  misplaced(ev, item, "in settings", "a setting name");
}

scene::SettingValue value_of(Evaluator& ev, const Item& item) {
  if (kind_of(*item.node) == ItemKind::word) return std::string(word_of(item));
  if (item.node->is(NodeKind::identifier) && !ev.lookup(item.node->string())) return item.node->string();
  Value v = ev.evaluate(item);
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  ev.fail(item, "a setting's value must be a number, boolean, word or string; found " + type_name(v));
}

}  // namespace

void read_settings(Evaluator& ev, const Item& block, const std::string& prefix, scene::Settings& target,
                   std::vector<scene::SettingAssignment>* record) {
  Cursor c(ev, block);
  while (std::optional<Item> key_item = c.next()) {
    std::string key = prefix + key_of(ev, *key_item);
    Item value = need_item(ev, c, "a value for '" + key + "'");
    if (kind_of(*value.node) == ItemKind::block) {
      read_settings(ev, value, key + ".", target, record);
      continue;
    }
    scene::SettingValue v = value_of(ev, value);
    if (std::optional<std::string> error = scene::apply_setting(target, key, v)) {
      if (error->rfind("unknown setting", 0) == 0) ev.fail(*key_item, *error + setting_suggestion(key));
      ev.fail(value, *error);
    }
    if (record) record->push_back({key, v, ev.location(value)});
  }
}

void read_variant(Evaluator& ev, Cursor& c, const Item& word, SceneBuilder& b) {
  Item name_item = need_item(ev, c, "the variant's name");
  scene::Variant variant;
  variant.name = ev.string(name_item, "for the variant's name");
  variant.where = ev.location(word);
  if (b.scene.find_variant(variant.name)) ev.fail(name_item, "variant '" + variant.name + "' is defined twice");
  scene::Settings check;
  read_settings(ev, expect_block(ev, c, word), "", check, &variant.assignments);
  b.scene.variants.push_back(std::move(variant));
}

}  // namespace thrifty::lang
