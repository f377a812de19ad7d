#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <string>

#include "gather/cli/console_progress.h"
#include "gather/cli/interrupt.h"

namespace thrifty::cli {
namespace {

// Everything written to a temporary FILE*.
std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string out;
  char buf[256];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) out.append(buf, n);
  return out;
}

// Removes the "1.23 s" figures so the text can be compared exactly.
std::string without_seconds(std::string text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(text[i]))) {
      while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
      out += '#';
    }
    if (i < text.size()) out += text[i];
  }
  return out;
}

TEST(ConsoleProgress, OneLinePerTopLevelPhaseOffATerminal) {
  // Off a terminal a quick phase prints one line when it ends; nested phases and advances print nothing.
  std::FILE* f = std::tmpfile();
  {
    ConsoleProgress p(false, false, f);
    p.begin("radiosity", 0);
    p.begin("refine", 100);
    p.advance(50);
    p.end();
    p.end();
    p.begin("gather", 10);
    p.end();
  }
  EXPECT_EQ(without_seconds(contents(f)), "radiosity: # s\ngather: # s\n");
  std::fclose(f);
}

TEST(ConsoleProgress, QuietPrintsOnlyMessages) {
  // Quiet mode draws no progress but still prints warnings handed to message().
  std::FILE* f = std::tmpfile();
  {
    ConsoleProgress p(true, true, f);
    p.begin("gather", 10);
    p.message("warning: x\n");
    p.end();
  }
  EXPECT_EQ(contents(f), "warning: x\n");
  std::fclose(f);
}

TEST(ConsoleProgress, TerminalLineIsDrawnInPlace) {
  // On a terminal the live line starts with a carriage return and the phase ends on its own line.
  std::FILE* f = std::tmpfile();
  {
    ConsoleProgress p(false, true, f);
    p.begin("gather", 4);
    p.advance(1);
    p.end();
  }
  std::string text = contents(f);
  EXPECT_EQ(text.rfind("\r\033[Kgather", 0), 0u);
  EXPECT_NE(text.find("\r\033[Kgather: "), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
  std::fclose(f);
}

TEST(ConsoleProgress, InterruptedPhaseSaysSo) {
  // A phase that ends after cancel() is marked interrupted.
  std::FILE* f = std::tmpfile();
  {
    ConsoleProgress p(false, false, f);
    p.begin("gather", 0);
    p.cancel();
    p.end();
  }
  EXPECT_EQ(without_seconds(contents(f)), "gather: # s (interrupted)\n");
  std::fclose(f);
}

TEST(Interrupt, SigintCancelsTheGuardedProgress) {
  // While a guard lives, SIGINT cancels its progress instead of ending the process.
  scene::Progress progress;
  {
    InterruptGuard guard(progress);
    EXPECT_FALSE(progress.cancelled());
    std::raise(SIGINT);
    EXPECT_TRUE(progress.cancelled());
    EXPECT_TRUE(InterruptGuard::interrupted());
  }
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

}  // namespace
}  // namespace thrifty::cli
