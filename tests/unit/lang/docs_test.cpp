#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "lang/parse.h"

namespace thrifty::lang {
namespace {

const std::string kDoc = std::string(THRIFTY_SOURCE_DIR) + "/docs/scene-language.md";

/// A fenced block of the markdown: its info word ("scene", "text", ...), text and first line.
struct Block {
  std::string kind;
  std::string text;
  int line = 0;
};

std::string read_doc() {
  std::ifstream in(kDoc);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<Block> blocks(const std::string& doc) {
  std::vector<Block> out;
  std::istringstream in(doc);
  std::string line;
  Block* open = nullptr;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("```", 0) == 0) {
      if (open) {
        open = nullptr;
      } else {
        out.push_back({line.substr(3), "", number + 1});
        open = &out.back();
      }
    } else if (open) {
      open->text += line + "\n";
    }
  }
  return out;
}

// Every ```scene example parses without error or warning (snippets get a camera and a light first).
TEST(Docs, EverySceneExampleParses) {
  int count = 0;
  for (const Block& b : blocks(read_doc())) {
    if (b.kind != "scene") continue;
    std::string text = b.text;
    if (text.find("camera") == std::string::npos)
      text = "camera { location <0, 2, -10> look_at 0 }\n"
             "triangle { <0, 9, 0>, <1, 9, 0>, <0, 9, 1> material { emission 1 } }\n" +
             text;
    ParseResult r = parse_string(text, kDoc, {});
    std::string problems;
    for (const auto& d : r.diagnostics.items)
      if (d.severity == scene::Severity::error) problems += scene::format(d);
    for (const auto& d : r.diagnostics.items)
      if (d.severity == scene::Severity::warning && d.source_line.find("#warning") == std::string::npos)
        problems += scene::format(d);
    EXPECT_EQ(problems, "") << "example at docs/scene-language.md:" << b.line;
    ++count;
  }
  EXPECT_GE(count, 15);
}

// Every ```scene-error example fails with exactly the diagnostic of the ```text block after it.
TEST(Docs, EveryErrorExampleGivesTheShownDiagnostic) {
  std::vector<Block> all = blocks(read_doc());
  int count = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].kind != "scene-error") continue;
    ASSERT_LT(i + 1, all.size());
    ASSERT_EQ(all[i + 1].kind, "text") << "docs/scene-language.md:" << all[i].line;
    EXPECT_EQ(parse_string(all[i].text, "example.scene").diagnostics.format_all(), all[i + 1].text)
        << "example at docs/scene-language.md:" << all[i].line;
    ++count;
  }
  EXPECT_GE(count, 3);
}

// Every ```scene-warning example parses with exactly the warnings of the ```text block after it (snippets get a
// camera and a light first, on the same lines as the example's, so the positions match).
TEST(Docs, EveryWarningExampleGivesTheShownWarnings) {
  std::vector<Block> all = blocks(read_doc());
  int count = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].kind != "scene-warning") continue;
    ASSERT_LT(i + 1, all.size());
    ASSERT_EQ(all[i + 1].kind, "text") << "docs/scene-language.md:" << all[i].line;
    const std::string text = "camera { location <0, 2, -10> look_at 0 }\n"
                             "triangle { <0, 9, 0>, <1, 9, 0>, <0, 9, 1> material { emission 1 } }\n" + all[i].text;
    EXPECT_EQ(parse_string(text, "example.scene").diagnostics.format_all(), all[i + 1].text)
        << "example at docs/scene-language.md:" << all[i].line;
    ++count;
  }
  EXPECT_GE(count, 2);
}

// The settings table of the doc names every key of scene::setting_table().
TEST(Docs, SettingsTableHasEveryKey) {
  std::string doc = read_doc();
  for (const scene::SettingInfo& info : scene::setting_table())
    EXPECT_NE(doc.find("| `" + std::string(info.key) + "` |"), std::string::npos) << info.key;
}

}  // namespace
}  // namespace thrifty::lang
