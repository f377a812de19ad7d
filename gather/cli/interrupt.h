#pragma once
/// Ctrl-C: while an InterruptGuard lives, SIGINT cancels its Progress (the stages poll progress.cancelled() and
/// stop early) instead of killing the process; the handler then restores the default, so a second Ctrl-C ends the
/// process at once. The handler only stores to lock-free atomics, which is async-signal-safe.
#include "lang/scene/progress.h"

namespace thrifty::cli {

class InterruptGuard {
 public:
  explicit InterruptGuard(scene::Progress& progress);
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// True once a SIGINT arrived while a guard was installed.
  static bool interrupted();
};

}  // namespace thrifty::cli
