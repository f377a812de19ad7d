#pragma once
/// The scene language's one entry point: text in, plain scene description and diagnostics out.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lang/scene/diagnostic.h"
#include "lang/scene/progress.h"
#include "lang/scene/scene.h"

namespace thrifty::lang {

struct ParseOptions {
  std::vector<std::string> include_dirs;                      ///< searched after the including file's folder
  std::vector<std::pair<std::string, std::string>> defines;   ///< -D Name=value; value is an expression's text
  /// Polled while reading, parsing, evaluating and loading meshes: once cancelled (Ctrl-C) the parse stops within
  /// a fraction of a second with ParseResult::interrupted set. Not owned; may be null.
  const scene::Progress* progress = nullptr;
  /// The identifier `clock` of an animation frame (`thrifty render --frames`); unset: clock is 0, clock_on false.
  std::optional<double> clock;
};

struct ParseResult {
  scene::Scene scene;
  scene::Diagnostics diagnostics;  ///< errors, warnings, #debug output is printed as notes
  bool interrupted = false;        ///< ParseOptions::progress was cancelled; the scene is incomplete

  bool ok() const { return !interrupted && !diagnostics.has_errors(); }
};

/// Why `name` cannot be declared (`#declare name = ...`, `-D name=...`), or nullopt: a name is a letter or '_'
/// followed by letters, digits and '_', and not a reserved word.
std::optional<std::string> declared_name_error(std::string_view name);

/// Parses and validates a scene file. A missing file is an error diagnostic, never an exception.
ParseResult parse_file(const std::string& path, const ParseOptions& options = {});
/// Parses text as if it were the file `name` (includes resolve relative to name's folder).
ParseResult parse_string(std::string_view text, const std::string& name, const ParseOptions& options = {});

}  // namespace thrifty::lang
