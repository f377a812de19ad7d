#pragma once
/// The scene language's one entry point: text in, plain scene description and diagnostics out.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lang/scene/diagnostic.h"
#include "lang/scene/scene.h"

namespace thrifty::lang {

struct ParseOptions {
  std::vector<std::string> include_dirs;                      ///< searched after the including file's folder
  std::vector<std::pair<std::string, std::string>> defines;   ///< -D Name=value; value is an expression's text
};

struct ParseResult {
  scene::Scene scene;
  scene::Diagnostics diagnostics;  ///< errors, warnings, #debug output is printed as notes

  bool ok() const { return !diagnostics.has_errors(); }
};

/// Parses and validates a scene file. A missing file is an error diagnostic, never an exception.
ParseResult parse_file(const std::string& path, const ParseOptions& options = {});
/// Parses text as if it were the file `name` (includes resolve relative to name's folder).
ParseResult parse_string(std::string_view text, const std::string& name, const ParseOptions& options = {});

}  // namespace thrifty::lang
