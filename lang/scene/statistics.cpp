#include "lang/scene/statistics.h"

#include <cmath>
#include <cstdio>

namespace thrifty::scene {

void Statistics::set(std::string_view key, double value) {
  for (auto& [k, v] : entries_)
    if (k == key) {
      v = value;
      return;
    }
  entries_.emplace_back(std::string(key), value);
}

void Statistics::add(std::string_view key, double value) { set(key, get(key) + value); }

double Statistics::get(std::string_view key, double fallback) const {
  for (const auto& [k, v] : entries_)
    if (k == key) return v;
  return fallback;
}

bool Statistics::has(std::string_view key) const {
  for (const auto& [k, v] : entries_)
    if (k == key) return true;
  return false;
}

std::string Statistics::to_json() const {
  std::string out = "{\n";
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    char number[64];
    double v = entries_[i].second;
    if (std::isfinite(v))
      std::snprintf(number, sizeof number, "%.9g", v);
    else
      std::snprintf(number, sizeof number, "null");
    out += "  \"" + entries_[i].first + "\": " + number + (i + 1 < entries_.size() ? ",\n" : "\n");
  }
  return out + "}\n";
}

}  // namespace thrifty::scene
