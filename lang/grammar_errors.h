#pragma once
/// The one table of syntax error messages, one per PEGTL commit point, and the control that raises them.
/// Private to lang/ (included by syntax_tree.cpp only).
#include <cstdint>
#include <string>
#include <vector>

#include "lang/grammar.h"

namespace thrifty::lang::grammar {

/// Message raised when a must<Rule> fails. kUnexpected asks for a message describing what was found instead.
template <class Rule>
inline constexpr const char* error_message = nullptr;

inline constexpr const char kUnexpected[] = "<unexpected>";

// clang-format off
template <> inline constexpr const char* error_message<comment_rest> = "unterminated comment";
template <> inline constexpr const char* error_message<string_rest> = "unterminated string";
template <> inline constexpr const char* error_message<escape_code> = "unknown escape in string (use \\\" \\\\ \\n or \\t)";
template <> inline constexpr const char* error_message<digits> = "expected digits after the exponent 'e'";
template <> inline constexpr const char* error_message<expression> = "expected an expression";
template <> inline constexpr const char* error_message<vector_component> = "expected a number for the vector component";
template <> inline constexpr const char* error_message<sum> = "expected a value after the operator";
template <> inline constexpr const char* error_message<unary> = "expected a value after the operator";
template <> inline constexpr const char* error_message<product> = "expected a value after the operator";
template <> inline constexpr const char* error_message<comparison> = "expected a value after the operator";
template <> inline constexpr const char* error_message<conjunction> = "expected a value after '&'";
template <> inline constexpr const char* error_message<vector_comma> = "missing ',' between vector components";
template <> inline constexpr const char* error_message<vector_close> = "missing '>' to close the vector";
template <> inline constexpr const char* error_message<open_paren> = "expected '('";
template <> inline constexpr const char* error_message<close_paren> = "missing ')'";
template <> inline constexpr const char* error_message<conditional_colon> = "missing ':' in 'c ? a : b'";
template <> inline constexpr const char* error_message<token<component_name>> = "expected x, y or z after '.'";
template <> inline constexpr const char* error_message<close_brace> = kUnexpected;
template <> inline constexpr const char* error_message<end_directive> = kUnexpected;
template <> inline constexpr const char* error_message<end_of_file> = kUnexpected;
template <> inline constexpr const char* error_message<declared_name> = "expected a name to declare (reserved words cannot be declared)";
template <> inline constexpr const char* error_message<equals> = "expected '=' after the declared name";
template <> inline constexpr const char* error_message<declared_value> = "expected a value to declare";
template <> inline constexpr const char* error_message<semicolon> = "missing ';' after the declared value";
template <> inline constexpr const char* error_message<condition> = "expected a condition in parentheses";
template <> inline constexpr const char* error_message<for_open> = "expected '(' after #for";
template <> inline constexpr const char* error_message<loop_variable> = "expected the loop variable's name";
template <> inline constexpr const char* error_message<for_comma> = "missing ',' in #for (Name, start, end [, step])";
template <> inline constexpr const char* error_message<macro_name> = "expected the macro's name";
template <> inline constexpr const char* error_message<parameter> = "expected a parameter name";
// clang-format on

/// Where an opener (a '{', a directive with a body, a string or comment) began.
struct Opener {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::string what;  ///< "{", "#if", ...
};

/// A syntax error: position and final message.
struct SyntaxError {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::string message;
};

/// Parse state: the openers in force, innermost last, and the last string or comment start.
struct SyntaxState {
  std::vector<Opener> open;
  Opener literal;
};

template <class Rule>
inline constexpr const char* opener_text = nullptr;
template <> inline constexpr const char* opener_text<block> = "{";
template <> inline constexpr const char* opener_text<if_directive> = "#if";
template <> inline constexpr const char* opener_text<while_directive> = "#while";
template <> inline constexpr const char* opener_text<for_directive> = "#for";
template <> inline constexpr const char* opener_text<macro_directive> = "#macro";

/// Describes what stands at `text` where a closer or the end of the file was expected.
SyntaxError unexpected(const char* text, const char* end, std::uint32_t line, std::uint32_t column,
                       const SyntaxState& state, bool want_brace, bool want_end);

template <class Rule>
struct control : p::normal<Rule> {
  template <class Input>
  static Opener here(const Input& in, const char* what) {
    return {static_cast<std::uint32_t>(in.iterator().line), static_cast<std::uint32_t>(in.iterator().column), what};
  }

  template <class Input, class... States>
  static void start(const Input& in, SyntaxState& state, States&&...) {
    if constexpr (opener_text<Rule> != nullptr) state.open.push_back(here(in, opener_text<Rule>));
    if constexpr (std::is_same_v<Rule, string_literal> || std::is_same_v<Rule, block_comment>)
      state.literal = here(in, "");
  }
  template <class Input, class... States>
  static void success(const Input&, SyntaxState& state, States&&...) {
    if constexpr (opener_text<Rule> != nullptr) state.open.pop_back();
  }
  template <class Input, class... States>
  static void failure(const Input&, SyntaxState& state, States&&...) {
    if constexpr (opener_text<Rule> != nullptr) state.open.pop_back();
  }

  template <class Input, class... States>
  [[noreturn]] static void raise(const Input& in, SyntaxState& state, States&&...) {
    static_assert(error_message<Rule> != nullptr, "every commit point needs a message in grammar_errors.h");
    const auto line = static_cast<std::uint32_t>(in.iterator().line);
    const auto column = static_cast<std::uint32_t>(in.iterator().column);
    if constexpr (std::is_same_v<Rule, string_rest> || std::is_same_v<Rule, comment_rest>) {
      throw SyntaxError{state.literal.line, state.literal.column, error_message<Rule>};
    } else if constexpr (error_message<Rule> == kUnexpected) {
      throw unexpected(in.current(), in.end(), line, column, state, std::is_same_v<Rule, close_brace>,
                       std::is_same_v<Rule, end_directive>);
    } else {
      throw SyntaxError{line, column, error_message<Rule>};
    }
  }
};

}  // namespace thrifty::lang::grammar
