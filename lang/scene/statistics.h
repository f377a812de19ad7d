#pragma once
/// Named figures of a run (counts, seconds), in the order first set; written to OUT.stats.json by the CLI.
/// Not thread-safe: stages fill it from their calling thread.
#include <chrono>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace thrifty::scene {

class Statistics {
 public:
  /// Sets a figure, replacing an earlier value of the same key. Keys are dotted: "hr.links", "time.gather.vis".
  void set(std::string_view key, double value);
  /// Adds to a figure (0 if absent).
  void add(std::string_view key, double value);
  /// The figure, or `fallback` if it was never set.
  double get(std::string_view key, double fallback = 0.0) const;
  bool has(std::string_view key) const;
  const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }
  /// A flat JSON object {"key": value, ...}.
  std::string to_json() const;

 private:
  std::vector<std::pair<std::string, double>> entries_;
};

/// Measures wall time from construction; `seconds()` reads it.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace thrifty::scene
