#include "support/stop_request.h"

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <initializer_list>

namespace bluefoot::sim {
namespace {

volatile std::sig_atomic_t g_signal = 0;  // the first stop signal, 0 if none
bool g_parent_gone = false;
pid_t g_parent = 0;
unsigned g_polls = 0;

extern "C" void on_stop_signal(int signum) {
  if (g_signal == 0) {
    g_signal = signum;
  }
}

void arm_parent_death() {
  g_parent = getppid();
  prctl(PR_SET_PDEATHSIG, SIGHUP);
  // The parent may have died before prctl(): then no signal will come, but the pid changed.
  if (getppid() != g_parent) {
    raise(SIGHUP);
  }
}

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGTERM, SIGINT, SIGHUP}) {
    sigaction(s, &sa, nullptr);
  }
  std::signal(SIGPIPE, SIG_IGN);
  arm_parent_death();
}

void die_with_parent() {
  arm_parent_death();
}

bool stop_requested() {
  if (g_signal != 0 || g_parent_gone) {
    return true;
  }
  // The parent-death signal covers the usual case; the pid check (every 64 polls, ~ms of wall
  // time) covers a parent that was a thread which exited, or a lost signal.
  if ((++g_polls & 63u) == 0 && g_parent != 0 && getppid() != g_parent) {
    g_parent_gone = true;
    return true;
  }
  return false;
}

const char* stop_reason() {
  switch (g_signal) {
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    case SIGHUP:
      return "SIGHUP";
    default:
      return g_parent_gone ? "parent exited" : "";
  }
}

int stop_exit_code() {
  if (g_signal != 0) {
    return 128 + g_signal;
  }
  return g_parent_gone ? 128 + SIGHUP : 0;
}

}  // namespace bluefoot::sim
