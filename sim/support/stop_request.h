// How a simulator program is told to stop early (issue 14): SIGTERM, SIGINT and SIGHUP set a flag
// that the run loop polls at each step boundary, and the program stops when its parent dies (the
// Linux parent-death signal, SIGHUP, and a check that its parent pid did not change), so that it
// never runs on alone, writing its log, after whoever started it is gone.
#pragma once

namespace bluefoot::sim {

/// Catches SIGTERM, SIGINT and SIGHUP (each sets the stop flag; the first one is remembered),
/// ignores SIGPIPE (a reader that went away must not cut the summary short) and arms the parent
/// death signal. Call first thing in main().
void install_stop_handlers();

/// Only the parent-death part: SIGHUP when the parent dies (default action: end the process),
/// raised at once if it is already gone. For programs with nothing to flush.
void die_with_parent();

/// True once a stop signal arrived or the parent is gone. Cheap: poll it every step.
bool stop_requested();

/// What stopped the run: "SIGTERM", "SIGINT", "SIGHUP", "parent exited"; "" if nothing did.
const char* stop_reason();

/// The conventional exit status of a program stopped that way: 128 + signal number (a parent that
/// exited counts as SIGHUP, the hang-up of whoever was in charge); 0 if nothing stopped it.
int stop_exit_code();

}  // namespace bluefoot::sim
