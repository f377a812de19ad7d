#include "lang/values.h"

#include <cstdio>

namespace thrifty::lang {

std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string vector_text(glm::dvec3 v) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "<%g, %g, %g>", v.x, v.y, v.z);
  return buf;
}

std::string type_name(const Value& v) {
  switch (v.index()) {
    case 0: return "a number";
    case 1: return "a boolean";
    case 2: return "a vector";
    case 3: return "a string";
    case 4: return "a material";
    case 5: return "an object";
    case 6: return "a colour";
    case 7: return "a pigment";
    case 8: return "a finish";
    case 9: return "a texture";
    case 10: return "a function";
    case 11: return "an array";
    case 12: return "a random stream";
    case 13: return "a declared " + std::get<IgnoredValue>(v).kind;
    default: return "a declared " + std::get<BlockValue>(v).kind;
  }
}

std::string value_text(const Value& v) {
  if (const double* d = std::get_if<double>(&v)) return number_text(*d);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const glm::dvec3* w = std::get_if<glm::dvec3>(&v)) return vector_text(*w);
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  if (const ColourValue* c = std::get_if<ColourValue>(&v)) {
    char buf[240];
    std::snprintf(buf, sizeof buf, "rgbft <%g, %g, %g, %g, %g>", c->rgb.x, c->rgb.y, c->rgb.z, c->filter,
                  c->transmit);
    return buf;
  }
  return type_name(v);
}

}  // namespace thrifty::lang
