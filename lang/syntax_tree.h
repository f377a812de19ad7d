#pragma once
/// A source file read into its syntax tree (PEGTL parse tree nodes), kept alive for the whole parse because
/// loops and macros walk their bodies again and again. Private to lang/.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/parse_tree.hpp>

namespace thrifty::lang {

using Node = tao::pegtl::parse_tree::node;

/// A syntax error at a line and column of a file, with its final message.
struct SourceError {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::string message;
};

/// One file's text and tree. Not copyable (the tree points into the text).
struct SourceFile {
  std::string name;  ///< as shown in diagnostics
  std::string text;
  std::unique_ptr<tao::pegtl::memory_input<>> input;
  std::unique_ptr<Node> root;

  /// The statements of the file (the children of its top-level body).
  const Node& body() const { return *root->children.front(); }
  /// The text of a 1-based line, without its line ending ("" past the end).
  std::string line(std::uint32_t number) const;
};

/// Parses a scene or include file. On a syntax error returns nullptr and sets `error`.
std::unique_ptr<SourceFile> parse_source(std::string name, std::string text, SourceError& error);
/// Parses the value text of a -D definition (one expression); the tree's body is the expression.
std::unique_ptr<SourceFile> parse_define(std::string name, std::string text, SourceError& error);

/// Line and column of a node's first character.
inline std::uint32_t line_of(const Node& n) { return static_cast<std::uint32_t>(n.m_begin.line); }
inline std::uint32_t column_of(const Node& n) { return static_cast<std::uint32_t>(n.m_begin.column); }

}  // namespace thrifty::lang
