#include "interrupt.hpp"

#include <csignal>

namespace optbench {

namespace {

// Lock-free atomics are async-signal-safe to store to.
std::atomic<int> arrived{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int signal) { arrived.store(signal); }

struct sigaction previous_int {};
struct sigaction previous_term {};

}  // namespace

InterruptGuard::InterruptGuard(bool active) : active_(active) {
  arrived.store(0);
  if (!active_) return;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

InterruptGuard::~InterruptGuard() {
  if (!active_) return;
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

bool interrupt_requested() { return arrived.load(std::memory_order_relaxed) != 0; }
int interrupt_signal() { return arrived.load(); }

}  // namespace optbench
