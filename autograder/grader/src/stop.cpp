// Stop requests (see confinement.hpp): a flag set by SIGINT/SIGTERM, polled by the sandbox's loop.
#include <signal.h>

#include <csignal>

#include "dynlab/grader/confinement.hpp"

namespace dynlab::grader {

namespace {

volatile std::sig_atomic_t stop_flag = 0;

void on_stop(int sig) { stop_flag = sig; }

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking wait returns EINTR and looks at the flag
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() { return stop_flag != 0; }

int stop_signal() { return stop_flag; }

}  // namespace dynlab::grader
