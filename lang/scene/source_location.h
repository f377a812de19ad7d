#pragma once
/// Where a scene item came from: file, line, column, and the chain of includes and macro calls that led there.
#include <cstdint>
#include <string>
#include <vector>

namespace thrifty::scene {

/// One position in a source file. Lines and columns count from 1; line 0 means "no location".
struct SourcePosition {
  std::string file;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

/// How a location was reached: "included from" or "in macro called from".
struct SourceFrame {
  enum class Kind { included_from, macro_call };
  Kind kind = Kind::included_from;
  SourcePosition position;
  std::string macro;  ///< macro name for Kind::macro_call
};

/// A position plus the chain of frames that led to it, innermost first.
struct SourceLocation {
  SourcePosition position;
  std::vector<SourceFrame> chain;

  bool known() const { return position.line != 0; }
};

}  // namespace thrifty::scene
