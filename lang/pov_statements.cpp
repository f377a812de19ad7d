// POV-Ray's global_settings: read where thrifty has a use for a value, else accepted with one warning per key.
#include "lang/statements.h"

namespace thrifty::lang {

void read_global_settings(Evaluator& ev, Cursor& outer, const Item& word) {
  Cursor c(ev, expect_block(ev, outer, word));
  while (std::optional<Item> item = c.next()) {
    std::string key = kind_of(*item->node) == ItemKind::word ? std::string(word_of(*item))
                      : item->node->is(NodeKind::identifier) ? item->node->string()
                                                             : std::string();
    if (key.empty()) misplaced(ev, *item, "in global_settings", "a global setting's name");
    if (key == "radiosity") {
      expect_block(ev, c, *item);
      ev.pov.radiosity = true;
      ev.warn_once("global radiosity", *item->node, item->context,
                   "POV-Ray's radiosity { ... } settings are ignored: thrifty's hierarchical radiosity always "
                   "runs, tuned by settings { radiosity { ... } }");
      continue;
    }
    if (key == "assumed_gamma") {
      read_number(ev, c, "the assumed gamma");
      ev.warn_once("assumed_gamma", *item->node, item->context,
                   "assumed_gamma is ignored: thrifty computes in linear light and writes 8-bit images as sRGB");
      continue;
    }
    if (key == "ambient_light") {
      Item value = need_item(ev, c, "the ambient light colour");
      ev.pov.ambient_light = ev.vector(value, "(a colour) after 'ambient_light'");
      continue;
    }
    // max_trace_level, adc_bailout, charset, photons { }, ...: a value or a block each, nothing to show.
    if (const Item* next = c.peek(); next && kind_of(*next->node) != ItemKind::word &&
                                     kind_of(*next->node) != ItemKind::comma)
      c.next();
    ev.warn_once("global " + key, *item->node, item->context,
                 "global_settings '" + key + "' is ignored: thrifty has no use for it");
  }
}

}  // namespace thrifty::lang
