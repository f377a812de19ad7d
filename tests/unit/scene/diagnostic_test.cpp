// Diagnostics print as file:line:col: error: message, the source line, a caret, then the include chain.
#include <gtest/gtest.h>

#include "lang/scene/diagnostic.h"

namespace thrifty::scene {
namespace {

TEST(Diagnostic, CaretUnderColumnWithChain) {
  Diagnostic d;
  d.location.position = {"a.scene", 3, 5};
  d.location.chain.push_back({SourceFrame::Kind::included_from, {"main.scene", 1, 1}, ""});
  d.location.chain.push_back({SourceFrame::Kind::macro_call, {"main.scene", 7, 3}, "Wall"});
  d.message = "unknown identifier 'boz'; did you mean 'box'?";
  d.source_line = "  { boz";
  EXPECT_EQ(format(d),
            "a.scene:3:5: error: unknown identifier 'boz'; did you mean 'box'?\n"
            "    { boz\n"
            "      ^\n"
            "main.scene:1:1: note: included from here\n"
            "main.scene:7:3: note: in macro 'Wall' called from here\n");
}

TEST(Diagnostic, WithoutLocation) {
  Diagnostic d;
  d.severity = Severity::warning;
  d.location.position.file = "x.scene";
  d.message = "the scene has no emitter";
  EXPECT_EQ(format(d), "x.scene: warning: the scene has no emitter\n");
}

}  // namespace
}  // namespace thrifty::scene
