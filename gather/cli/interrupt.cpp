#include "gather/cli/interrupt.h"

#include <atomic>
#include <csignal>

namespace thrifty::cli {
namespace {

std::atomic<scene::Progress*> g_target{nullptr};
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<scene::Progress*>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "the SIGINT handler needs lock-free atomics");

extern "C" void on_interrupt(int) {
  g_interrupted.store(true, std::memory_order_relaxed);
  if (scene::Progress* p = g_target.load(std::memory_order_relaxed)) p->cancel();
}

struct sigaction g_previous {};

}  // namespace

InterruptGuard::InterruptGuard(scene::Progress& progress) {
  g_target.store(&progress);
  sigaction(SIGINT, nullptr, &g_previous);
  // A process started with SIGINT ignored (nohup, a background job of a script) keeps ignoring it.
  if (g_previous.sa_handler == SIG_IGN) return;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // a second Ctrl-C gets the default action
  sigaction(SIGINT, &action, nullptr);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_previous, nullptr);
  g_target.store(nullptr);
}

bool InterruptGuard::interrupted() { return g_interrupted.load(std::memory_order_relaxed); }

}  // namespace thrifty::cli
