#pragma once
/// Progress drawn on stderr: on a terminal, one line redrawn in place (phase, percentage, elapsed time) by a
/// ticker thread ten times a second; elsewhere one line when a top-level phase ends ("radiosity: 1.2 s"), and
/// one when it starts if it is still running after kAnnounceAfter seconds. Quiet mode draws nothing. Phases
/// nest: a stage's own begin() inside the CLI's begin("radiosity") shows as "radiosity / refine" and prints no
/// line of its own off a terminal. begin/end/message from the calling thread, advance from any thread.
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "lang/scene/progress.h"
#include "lang/scene/statistics.h"

namespace thrifty::cli {

class ConsoleProgress : public scene::Progress {
 public:
  static constexpr double kAnnounceAfter = 2.0;  ///< seconds before a long phase's start is printed off a terminal

  /// `terminal`: draw in place (normally isatty(fileno(out))).
  ConsoleProgress(bool quiet, bool terminal, std::FILE* out = stderr);
  ~ConsoleProgress() override;

  void begin(std::string_view phase, std::uint64_t total) override;
  void advance(std::uint64_t units) override;
  void end() override;

  /// Prints `text` (ending in a newline) on the progress stream, clearing and redrawing the live line around it.
  /// Printed even when quiet (for warnings and errors).
  void message(std::string_view text);

 private:
  struct Phase {
    std::string name;
    std::uint64_t total = 0;
    std::uint64_t parent_done = 0;
    scene::Stopwatch clock;
  };

  std::string live_text() const;  // under mutex_
  void draw_live();               // under mutex_
  void clear_live();              // under mutex_
  void tick(std::stop_token stop);

  bool quiet_, terminal_;
  std::FILE* out_;
  std::mutex mutex_;
  std::vector<Phase> phases_;
  std::atomic<std::uint64_t> done_{0};
  bool line_shown_ = false;
  bool start_announced_ = false;
  std::jthread ticker_;
};

}  // namespace thrifty::cli
