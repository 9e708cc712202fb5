// SIGINT and SIGTERM during a long run: the handler only raises a flag; the
// search stops at its next evaluation and still writes its best result.
#pragma once

#include <stdexcept>

namespace twbmr {

// Thrown out of a simulation that was running when SIGINT or SIGTERM
// arrived (core/simulator.h looks every few hundred samples), so that no
// run, however long, keeps a stop waiting. Whoever started the run decides
// what survives: the tuner keeps its best evaluated set, a command writes
// nothing more.
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted() : std::runtime_error("interrupted") {}
};

// Installs the handlers (idempotent).
void InstallInterruptHandlers();
// True once SIGINT or SIGTERM arrived.
bool Interrupted();
// Throws RunInterrupted when Interrupted().
void ThrowIfInterrupted();
// Stops the run as SIGINT would (tune --stop-after).
void RequestStop();
// Lowers the flag again: a process that runs one job after another (the
// Python module, the tests) starts the next one afresh.
void ClearStop();
// 130 for SIGINT, 143 for SIGTERM, 0 when none arrived.
int InterruptExitStatus();

}  // namespace twbmr
