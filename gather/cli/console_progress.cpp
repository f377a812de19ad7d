#include "gather/cli/console_progress.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>

namespace thrifty::cli {

ConsoleProgress::ConsoleProgress(bool quiet, bool terminal, std::FILE* out)
    : quiet_(quiet), terminal_(terminal), out_(out) {
  if (!quiet_) ticker_ = std::jthread([this](std::stop_token stop) { tick(stop); });
}

ConsoleProgress::~ConsoleProgress() {
  if (ticker_.joinable()) {
    ticker_.request_stop();
    ticker_.join();
  }
  std::lock_guard lock(mutex_);
  clear_live();
}

void ConsoleProgress::begin(std::string_view phase, std::uint64_t total) {
  std::lock_guard lock(mutex_);
  Phase p;
  p.name = phase;
  p.total = total;
  p.parent_done = done_.exchange(0);
  phases_.push_back(std::move(p));
  if (quiet_) return;
  if (terminal_) draw_live();
  if (phases_.size() == 1) start_announced_ = false;
}

void ConsoleProgress::advance(std::uint64_t units) { done_.fetch_add(units, std::memory_order_relaxed); }

void ConsoleProgress::end() {
  std::lock_guard lock(mutex_);
  if (phases_.empty()) return;
  Phase p = std::move(phases_.back());
  phases_.pop_back();
  done_.store(p.parent_done);
  if (quiet_) return;
  if (phases_.empty()) {
    clear_live();
    std::fprintf(out_, "%s: %.2f s%s\n", p.name.c_str(), p.clock.seconds(), cancelled() ? " (interrupted)" : "");
    std::fflush(out_);
  } else if (terminal_) {
    draw_live();
  }
}

void ConsoleProgress::message(std::string_view text) {
  std::lock_guard lock(mutex_);
  bool was_shown = line_shown_;
  clear_live();
  std::fwrite(text.data(), 1, text.size(), out_);
  std::fflush(out_);
  if (was_shown) draw_live();
}

std::string ConsoleProgress::live_text() const {
  std::string label;
  for (const Phase& p : phases_)
    if (label.empty() || p.name != phases_.front().name) label += (label.empty() ? "" : " / ") + p.name;
  const Phase& inner = phases_.back();
  char tail[64];
  if (inner.total > 0) {
    double percent = std::min(100.0, 100.0 * static_cast<double>(done_.load()) / static_cast<double>(inner.total));
    std::snprintf(tail, sizeof tail, "  %3.0f%%  %.1f s", percent, phases_.front().clock.seconds());
  } else {
    std::snprintf(tail, sizeof tail, "  %.1f s", phases_.front().clock.seconds());
  }
  return label + tail;
}

void ConsoleProgress::draw_live() {
  if (quiet_ || !terminal_ || phases_.empty()) return;
  std::fprintf(out_, "\r\033[K%s", live_text().c_str());
  std::fflush(out_);
  line_shown_ = true;
}

void ConsoleProgress::clear_live() {
  if (!line_shown_) return;
  std::fprintf(out_, "\r\033[K");
  std::fflush(out_);
  line_shown_ = false;
}

void ConsoleProgress::tick(std::stop_token stop) {
  std::mutex wait_mutex;
  std::condition_variable_any wake;
  std::unique_lock wait_lock(wait_mutex);
  while (!stop.stop_requested()) {
    wake.wait_for(wait_lock, stop, std::chrono::milliseconds(100), [] { return false; });
    if (stop.stop_requested()) break;
    std::lock_guard lock(mutex_);
    if (terminal_) {
      draw_live();
    } else if (!phases_.empty() && !start_announced_ && phases_.front().clock.seconds() >= kAnnounceAfter) {
      std::fprintf(out_, "%s ...\n", phases_.front().name.c_str());
      std::fflush(out_);
      start_announced_ = true;
    }
  }
}

}  // namespace thrifty::cli
