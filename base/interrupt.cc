#include "base/interrupt.h"

#include <csignal>

namespace twbmr {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void OnSignal(int sig) { g_signal = sig; }

}  // namespace

void InstallInterruptHandlers() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

void RequestStop() { g_signal = SIGINT; }

bool Interrupted() { return g_signal != 0; }

int InterruptExitStatus() { return g_signal == 0 ? 0 : 128 + g_signal; }

}  // namespace twbmr
