#include "lang/syntax_tree.h"

#include "lang/grammar_errors.h"

namespace thrifty::lang {
namespace {

namespace g = grammar;
namespace pt = tao::pegtl::parse_tree;

// Which rules become nodes: leaves keep their text; operator chains fold away when they hold one operand.
template <class Rule>
using selector = pt::selector<
    Rule,
    pt::store_content::on<g::number, g::string_literal, g::constant, g::function_name, g::identifier, g::word,
                          g::unary_operator, g::product_operator, g::sum_operator, g::compare_operator,
                          g::and_operator, g::or_operator, g::component_name, g::comma, g::close_brace,
                          g::hash_declare, g::hash_local, g::hash_debug, g::hash_warning, g::hash_error>,
    pt::remove_content::on<g::body, g::block, g::vector_literal, g::function_call, g::macro_call, g::colour,
                           g::member, g::negation, g::declare, g::declared_object, g::include, g::if_directive,
                           g::elseif_branch, g::else_branch, g::while_directive, g::for_directive,
                           g::macro_directive, g::message_directive>,
    pt::fold_one::on<g::expression, g::conditional, g::disjunction, g::conjunction, g::comparison, g::sum,
                     g::product, g::postfix>>;

template <class Rule>
std::unique_ptr<SourceFile> parse_as(std::string name, std::string text, SourceError& error) {
  auto file = std::make_unique<SourceFile>();
  file->name = std::move(name);
  file->text = std::move(text);
  file->input = std::make_unique<tao::pegtl::memory_input<>>(file->text.data(), file->text.size(), file->name);
  g::SyntaxState state;
  try {
    file->root = pt::parse<Rule, selector, tao::pegtl::nothing, g::control>(*file->input, state);
  } catch (const g::SyntaxError& e) {
    error = {e.line, e.column, e.message};
    return nullptr;
  }
  if (!file->root || file->root->children.empty()) {
    error = {1, 1, "cannot read the file"};
    return nullptr;
  }
  return file;
}

}  // namespace

namespace grammar {

SyntaxError unexpected(const char* text, const char* end, std::uint32_t line, std::uint32_t column,
                       const SyntaxState& state, bool want_brace, bool want_end) {
  if (text == end) {
    if ((want_brace || want_end) && !state.open.empty()) {
      const Opener& o = state.open.back();
      return {o.line, o.column, want_brace ? "missing '}' for this '{'" : "missing '#end' for this '" + o.what + "'"};
    }
    return {line, column, "unexpected end of file"};
  }
  std::string_view rest(text, static_cast<std::size_t>(end - text));
  if (rest.front() == '#') {
    std::size_t n = 1;
    while (n < rest.size() && (std::isalnum(static_cast<unsigned char>(rest[n])) || rest[n] == '_')) ++n;
    std::string name(rest.substr(0, n));
    if (name == "#end" || name == "#else" || name == "#elseif") {
      if (want_brace) return {line, column, "missing '}' before '" + name + "'"};
      return {line, column, "'" + name + "' without a matching #if, #while, #for or #macro"};
    }
    return {line, column, "unknown directive '" + name + "'"};
  }
  if (rest.front() == '}') {
    if (want_end && !state.open.empty())
      return {line, column, "missing '#end' for the '" + state.open.back().what + "' on line " +
                                std::to_string(state.open.back().line)};
    return {line, column, "unexpected '}' with no '{' open"};
  }
  const auto c = static_cast<unsigned char>(rest.front());
  if (c < 0x20 || c >= 0x7f) {
    char code[8];
    std::snprintf(code, sizeof code, "0x%02X", c);
    return {line, column, std::string("unexpected byte ") + code};
  }
  return {line, column, std::string("unexpected character '") + static_cast<char>(c) + "'"};
}

}  // namespace grammar

std::string SourceFile::line(std::uint32_t number) const {
  std::size_t start = 0;
  for (std::uint32_t i = 1; i < number; ++i) {
    start = text.find('\n', start);
    if (start == std::string::npos) return {};
    ++start;
  }
  std::size_t stop = text.find('\n', start);
  std::string out = text.substr(start, stop == std::string::npos ? std::string::npos : stop - start);
  if (!out.empty() && out.back() == '\r') out.pop_back();
  return out;
}

std::unique_ptr<SourceFile> parse_source(std::string name, std::string text, SourceError& error) {
  return parse_as<grammar::file>(std::move(name), std::move(text), error);
}

std::unique_ptr<SourceFile> parse_define(std::string name, std::string text, SourceError& error) {
  return parse_as<grammar::define_value>(std::move(name), std::move(text), error);
}

}  // namespace thrifty::lang
