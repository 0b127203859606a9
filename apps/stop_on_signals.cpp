#include "apps/stop_on_signals.hpp"

namespace chainscope::apps {

namespace {

sim::StopRequest* g_request = nullptr;

// Async-signal-safe: a store to a lock-free atomic. The other signal is put back to its
// default too, so that any second signal ends the process.
void request_stop(int sig) {
  if (g_request) g_request->request(sig);
  std::signal(sig == SIGINT ? SIGTERM : SIGINT, SIG_DFL);
}

}  // namespace

StopOnSignals::StopOnSignals(sim::StopRequest& request) {
  g_request = &request;
  struct sigaction sa {};
  sa.sa_handler = request_stop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART | SA_RESETHAND;  // system calls go on; the next signal has its default action
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

StopOnSignals::~StopOnSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  g_request = nullptr;
}

}  // namespace chainscope::apps
