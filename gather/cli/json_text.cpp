#include "gather/cli/json_text.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace thrifty::cli {
namespace {

using Json = nlohmann::ordered_json;

std::string scalar(const Json& value) { return value.dump(-1, ' ', false, Json::error_handler_t::replace); }

void write(const Json& value, int depth, int one_line_from, std::string& out) {
  if (!value.is_structured()) return void(out += scalar(value));
  const bool one_line = depth >= one_line_from;
  const std::string pad(2 * (depth + 1), ' ');
  out += value.is_object() ? '{' : '[';
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it, first = false) {
    if (!first) out += ',';
    out += one_line ? (first ? "" : " ") : "\n" + pad;
    if (value.is_object()) out += scalar(Json(it.key())) + ": ";
    write(*it, depth + 1, one_line_from, out);
  }
  if (!one_line && !value.empty()) out += "\n" + std::string(2 * depth, ' ');
  out += value.is_object() ? '}' : ']';
}

}  // namespace

std::string json_text(const Json& value, int one_line_from) {
  std::string out;
  write(value, 0, one_line_from, out);
  return out + "\n";
}

std::string json_string(std::string_view text) { return scalar(Json(std::string(text))); }

Json json_figure(double value, int digits) {
  if (!std::isfinite(value)) return nullptr;
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  double rounded = std::strtod(text, nullptr);
  // Whole numbers print without ".0" (40, not 40.0), as people and the earlier files wrote them.
  if (rounded == std::floor(rounded) && std::fabs(rounded) < 9007199254740992.0)
    return static_cast<std::int64_t>(rounded);
  return rounded;
}

std::string statistics_json(const scene::Statistics& statistics) {
  Json object = Json::object();
  for (const auto& [key, value] : statistics.entries()) object[key] = json_figure(value, 9);
  return json_text(object, 1);
}

}  // namespace thrifty::cli
