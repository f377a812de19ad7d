#pragma once
/// The syntax tree of a source file: plain nodes that remember their kind, text and position, kept for the whole
/// parse because loops and macros walk their bodies again and again. Built by grammar.cpp (the one place that
/// sees PEGTL). Private to lang/.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace thrifty::scene {
class Progress;
}

namespace thrifty::lang {

/// What a node is: the grammar rules kept in the tree.
enum class NodeKind {
  body, block, close_brace, word, comma,
  number, string_literal, constant, identifier, vector_literal, colour, function_call, function_name, macro_call,
  postfix, member, component_name, negation, unary_operator, product, product_operator, sum, sum_operator,
  comparison, compare_operator, conjunction, and_operator, disjunction, or_operator, conditional,
  declare, hash_declare, hash_local, declared_object, include, if_directive, elseif_branch, else_branch,
  while_directive, for_directive, macro_directive, message_directive, hash_debug, hash_warning, hash_error,
  bracket, colour_word, colour_part, colour_expression, colour_item, version_directive, ifdef_directive,
  ifndef_directive, undef_directive, case_clause, range_clause, switch_directive, break_directive, default_directive,
  function_literal, function_parameter, array_literal, array_index, object_argument,
  file_directive, read_directive,
};

/// One node: its kind, its text (for tokens; empty for structures), where it starts, its children.
struct Node {
  NodeKind kind = NodeKind::body;
  std::string text;
  std::uint32_t line = 0;    ///< 1-based
  std::uint32_t column = 0;  ///< 1-based, in bytes
  std::vector<std::unique_ptr<Node>> children;

  bool is(NodeKind k) const { return kind == k; }
  const std::string& string() const { return text; }
  std::string_view string_view() const { return text; }
};

/// Deepest nesting of the recursive constructs in one file (blocks, directives with a body, expressions, vectors,
/// unary operators): deeper text is a syntax error at the innermost construct, not a stack overflow.
constexpr std::size_t kMaxSyntaxDepth = 256;

/// A syntax error at a line and column of a file, with its final message.
struct SourceError {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::string message;
  bool interrupted = false;  ///< the parse stopped because its progress was cancelled, not at an error
};

/// One file's text and tree.
struct SourceFile {
  std::string name;  ///< as shown in diagnostics
  std::string text;
  std::unique_ptr<Node> root;

  /// The statements of the file (its top-level body), or a -D value's expression.
  const Node& body() const { return *root; }
  /// The text of a 1-based line, without its line ending ("" past the end).
  std::string line(std::uint32_t number) const;
};

/// Parses a scene or include file. On a syntax error returns nullptr and sets `error`. Once `progress` (may be
/// null) is cancelled, stops with error.interrupted set.
std::unique_ptr<SourceFile> parse_source(std::string name, std::string text, SourceError& error,
                                         const scene::Progress* progress = nullptr);
/// Parses the value text of a -D definition (one expression).
std::unique_ptr<SourceFile> parse_define(std::string name, std::string text, SourceError& error);
/// The number of problems PEGTL's analyze() finds in the grammar (rules that could loop without consuming).
std::size_t grammar_problems();

inline std::uint32_t line_of(const Node& n) { return n.line; }
inline std::uint32_t column_of(const Node& n) { return n.column; }

}  // namespace thrifty::lang
