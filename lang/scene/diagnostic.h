#pragma once
/// Errors and warnings about the user's input, and their one printed form:
///   file:line:col: error: message
///     source line
///         ^
///   file:line:col: note: included from here
#include <string>
#include <vector>

#include "lang/scene/source_location.h"

namespace thrifty::scene {

enum class Severity { error, warning, note };

/// One message about the input, at a location.
struct Diagnostic {
  Severity severity = Severity::error;
  SourceLocation location;
  std::string message;
  /// The text of the source line; when empty, format() reads it from location.position.file.
  std::string source_line;
};

/// Formats one diagnostic with its caret and its include / macro chain. Ends with a newline.
std::string format(const Diagnostic& diagnostic);

/// A list of diagnostics, in the order they were found.
struct Diagnostics {
  std::vector<Diagnostic> items;

  void error(const SourceLocation& where, std::string message);
  void warning(const SourceLocation& where, std::string message);
  bool has_errors() const;
  std::string format_all() const;
};

}  // namespace thrifty::scene
