#include "base/interrupt.h"

#include <atomic>
#include <csignal>

namespace twbmr {
namespace {

// Lock-free, so the handler may store to it; read from every search thread.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void OnSignal(int sig) { g_signal.store(sig, std::memory_order_relaxed); }

}  // namespace

void InstallInterruptHandlers() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

void RequestStop() { g_signal.store(SIGINT, std::memory_order_relaxed); }

void ClearStop() { g_signal.store(0, std::memory_order_relaxed); }

bool Interrupted() { return g_signal.load(std::memory_order_relaxed) != 0; }

void ThrowIfInterrupted() {
  if (Interrupted()) throw RunInterrupted();
}

int InterruptExitStatus() {
  const int sig = g_signal.load(std::memory_order_relaxed);
  return sig == 0 ? 0 : 128 + sig;
}

}  // namespace twbmr
