#pragma once
/// Progress of long work, reported by the stages and drawn by the CLI; also how a stage learns it should stop
/// (Ctrl-C). `advance` and `cancelled` may be called from any thread; `begin` and `end` from the calling thread.
#include <atomic>
#include <cstdint>
#include <string_view>

namespace thrifty::scene {

class Progress {
 public:
  virtual ~Progress() = default;
  /// A new phase ("parse", "radiosity", "gather") with `total` units of work (0 if unknown).
  virtual void begin(std::string_view phase, std::uint64_t total) {}
  /// `units` more units are done.
  virtual void advance(std::uint64_t units) {}
  /// The phase is over.
  virtual void end() {}
  /// True once the user asked to stop; long loops check it and return early.
  bool cancelled() const { return cancel_.load(std::memory_order_relaxed); }
  void cancel() { cancel_.store(true, std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancel_{false};
};

/// Reports nothing; for tests and library callers.
inline Progress& silent_progress() {
  static Progress p;
  return p;
}

}  // namespace thrifty::scene
