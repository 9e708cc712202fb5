// SIGINT and SIGTERM during a long run: the handler only raises a flag; the
// search stops at its next evaluation and still writes its best result.
#pragma once

namespace twbmr {

// Installs the handlers (idempotent).
void InstallInterruptHandlers();
// True once SIGINT or SIGTERM arrived.
bool Interrupted();
// Stops the run as SIGINT would (tune --stop-after).
void RequestStop();
// Lowers the flag again: a process that runs one job after another (the
// Python module, the tests) starts the next one afresh.
void ClearStop();
// 130 for SIGINT, 143 for SIGTERM, 0 when none arrived.
int InterruptExitStatus();

}  // namespace twbmr
