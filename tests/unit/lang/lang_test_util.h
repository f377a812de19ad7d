#pragma once
// Helpers for the scene-language tests: parse text with or without a default camera and light.
#include <string>

#include "lang/parse.h"

namespace thrifty::lang::testing {

/// A camera and an emitting triangle, so a snippet parses without the whole-scene diagnostics.
inline const std::string kCameraAndLight =
    "camera { location <0, 0, -5> look_at <0, 0, 0> }\n"
    "triangle { <0, 9, 0>, <1, 9, 0>, <0, 9, 1> material { diffuse 0.5 emission 1 } }\n";

/// Parses `text` as t.scene after the default camera and light.
inline ParseResult parse_snippet(const std::string& text, const ParseOptions& options = {}) {
  return parse_string(kCameraAndLight + text, "t.scene", options);
}

/// The formatted diagnostics of parsing `text` as t.scene (no camera or light added).
inline std::string errors_of(const std::string& text, const ParseOptions& options = {}) {
  return parse_string(text, "t.scene", options).diagnostics.format_all();
}

/// The text `#debug` prints for an expression, or the diagnostics if it fails.
inline std::string value_of(const std::string& expression) {
  ParseResult r = parse_snippet("#debug " + expression + "\n");
  for (const auto& d : r.diagnostics.items)
    if (d.severity == scene::Severity::note) return d.message;
  return r.diagnostics.format_all();
}

/// The messages of r's diagnostics of one severity, in order, each followed by `separator`.
inline std::string messages_of(const ParseResult& r, scene::Severity severity, const std::string& separator) {
  std::string out;
  for (const auto& d : r.diagnostics.items)
    if (d.severity == severity) out += d.message + separator;
  return out;
}

/// The warnings of r, one a line.
inline std::string warnings_of(const ParseResult& r) { return messages_of(r, scene::Severity::warning, "\n"); }

}  // namespace thrifty::lang::testing
