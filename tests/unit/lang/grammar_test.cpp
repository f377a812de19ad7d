#include <gtest/gtest.h>

#include "lang/syntax_tree.h"

namespace thrifty::lang {
namespace {

std::string syntax_error(const std::string& text) {
  SourceError error;
  auto file = parse_source("t.scene", text, error);
  if (file) return "ok";
  return std::to_string(error.line) + ":" + std::to_string(error.column) + ": " + error.message;
}

// PEGTL's analyze() finds no rule of the grammar that can loop without consuming input.
TEST(Grammar, AnalyzeFindsNoProblems) { EXPECT_EQ(grammar_problems(), 0u); }

// Every lexical form of the language is accepted: comments, numbers, strings with escapes, identifiers.
TEST(Grammar, AcceptsLexicalForms) {
  EXPECT_EQ(syntax_error("// line\n/* block\n */ #declare A = 12 + -3.5 * .5 - 1e-3 + 2E+2;\n"), "ok");
  EXPECT_EQ(syntax_error("#declare S = \"a \\\" b \\\\ c \\n\";"), "ok");
  EXPECT_EQ(syntax_error("#declare V = <1, 2, (3 > 2)> * x + rgb 0.5 - rgb <1, 0, 0>;"), "ok");
  EXPECT_EQ(syntax_error("#declare C = A < 2 ? sin(pi) : max(1, 2, 3); #declare D = V.x + V.y;"), "ok");
}

// Items and directives nest; each closer is checked.
TEST(Grammar, AcceptsItemsAndDirectives) {
  EXPECT_EQ(syntax_error("sphere { <0,0,0>, 1 subdivisions 2 translate x }\n"
                         "#if (1) box { 0, 1 } #elseif (0) #else #end\n"
                         "#while (0) #end #for (I, 1, 3) #end #for (I, 1, 3, 2) #end\n"
                         "#macro M(a, b) sphere { a, b } #end M(1, 2)\n"
                         "#declare O = union { M(1, 2) };\n#debug \"x\"\n"),
            "ok");
}

// Syntax errors point at the spot with the table's message.
TEST(Grammar, ReportsSyntaxErrors) {
  EXPECT_EQ(syntax_error("#declare S = \"abc\n"), "1:14: unterminated string");
  EXPECT_EQ(syntax_error("box { 0, 1 }\n/* open"), "2:1: unterminated comment");
  EXPECT_EQ(syntax_error("#declare V = <1, 2, , 3>;"), "1:21: expected a number for the vector component");
  EXPECT_EQ(syntax_error("#declare V = <1, 2, 3, >;"), "ok");  // a trailing comma, as POV-Ray allows
  EXPECT_EQ(syntax_error("#declare V = <1, 2, 3;"), "1:22: missing '>' to close the vector");
  EXPECT_EQ(syntax_error("sphere { 0, 1\n"), "1:8: missing '}' for this '{'");
  EXPECT_EQ(syntax_error("#declare A = 1\nbox"), "2:1: missing ';' after the declared value");
  EXPECT_EQ(syntax_error("box { 0, 1 } @"), "1:14: unexpected character '@'");
  EXPECT_EQ(syntax_error("#if (1)\n"), "1:1: missing '#end' for this '#if'");
  EXPECT_EQ(syntax_error("#end"), "1:1: '#end' without a matching #if, #ifdef, #ifndef, #switch, #while, #for or #macro");
  EXPECT_EQ(syntax_error("#case (1)"), "1:1: '#case' outside a #switch");
  EXPECT_EQ(syntax_error("#switch (1)\n#case (1) box { 0, 1 }\n"), "1:1: missing '#end' for this '#switch'");
  EXPECT_EQ(syntax_error("#ifndef (A)\n"), "1:1: missing '#end' for this '#ifndef'");
  EXPECT_EQ(syntax_error("#ifdef A\n#end"), "1:8: expected a name in parentheses: #ifdef (Name)");
  EXPECT_EQ(syntax_error("#range (1 2)"), "1:1: '#range' outside a #switch");
  EXPECT_EQ(syntax_error("#switch (1) #range (1 2) #end"), "1:23: missing ',' in #range (low, high)");
  EXPECT_EQ(syntax_error("#default box"), "1:10: expected '{' after #default");
  EXPECT_EQ(syntax_error("#declare C = color;"), "1:19: expected a colour after 'color' (a value, or red, green, blue, filter, transmit items)");
  EXPECT_EQ(syntax_error("box { [0 1 }"), "1:12: missing ']' to close the '['");
  EXPECT_EQ(syntax_error("#declar A = 1;"), "1:1: unknown directive '#declar'");
  EXPECT_EQ(syntax_error("}"), "1:1: unexpected '}' with no '{' open");
}

}  // namespace
}  // namespace thrifty::lang
