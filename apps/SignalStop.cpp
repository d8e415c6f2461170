#include "SignalStop.h"

#include <csignal>

namespace cgrasp::cli {

namespace {
std::atomic<bool> g_signalled{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

void onSignal(int) {
  g_signalled.store(true);
}

struct sigaction g_previous_int, g_previous_term;
}  // namespace

SignalStop::SignalStop() {
  g_signalled.store(false);
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  // No SA_RESTART: a blocking wait returns early with EINTR and the loop sees the flag.
  action.sa_flags = 0;
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

SignalStop::~SignalStop() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

const std::atomic<bool>& SignalStop::flag() {
  return g_signalled;
}

}  // namespace cgrasp::cli
