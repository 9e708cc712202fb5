#include "batch/processes.h"

#include <cstdlib>

#include <fmt/format.h>

#ifdef TWBMR_MPI
#include <mpi.h>
#endif

#include "base/interrupt.h"

namespace twbmr {
namespace {

int g_rank = 0;
int g_count = 1;
CollectiveTraffic g_traffic;
int g_claims = 0;  // one process's counter
#ifdef TWBMR_MPI
bool g_mpi = false;  // this process initialised MPI
MPI_Win g_counter_window = MPI_WIN_NULL;
int* g_counter = nullptr;

// Launchers set one of these in the environment of every rank they start; a
// plain `twbmr ...` has none and does not initialise MPI (no singleton
// start-up, no need for a launcher on a laptop).
bool StartedByMpiLauncher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}
#endif

}  // namespace

ProcessSession::ProcessSession(int* argc, char*** argv) {
#ifdef TWBMR_MPI
  if (!StartedByMpiLauncher()) return;
  // Only the main thread calls MPI: it serves the searchers' batches, and
  // the OpenMP workers inside a rank never communicate.
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_mpi = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_count);
  // The task counter lives on rank 0; a passive epoch for the whole run lets
  // the ranks fetch-and-add on it while rank 0 computes.
  MPI_Win_allocate(g_rank == 0 ? sizeof(int) : 0, sizeof(int), MPI_INFO_NULL, MPI_COMM_WORLD, &g_counter, &g_counter_window);
  if (g_rank == 0) *g_counter = 0;
  MPI_Win_lock_all(0, g_counter_window);
#else
  (void)argc;
  (void)argv;
#endif
}

ProcessSession::~ProcessSession() {
#ifdef TWBMR_MPI
  if (!g_mpi) return;
  MPI_Win_unlock_all(g_counter_window);
  MPI_Win_free(&g_counter_window);
  MPI_Finalize();
#endif
}

int ProcessRank() { return g_rank; }
int ProcessCount() { return g_count; }

void AbortAllProcesses(int status) {
#ifdef TWBMR_MPI
  if (g_mpi && g_count > 1) MPI_Abort(MPI_COMM_WORLD, status);
#endif
  std::exit(status);
}

std::vector<double> AllGatherDoubles(const std::vector<double>& mine) {
#ifdef TWBMR_MPI
  if (g_count > 1) {
    const int size = static_cast<int>(mine.size());
    std::vector<int> sizes(static_cast<std::size_t>(g_count)), offsets(static_cast<std::size_t>(g_count));
    MPI_Allgather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
    int total = 0;
    for (int r = 0; r < g_count; ++r) {
      offsets[r] = total;
      total += sizes[r];
    }
    std::vector<double> all(static_cast<std::size_t>(total));
    MPI_Allgatherv(mine.data(), size, MPI_DOUBLE, all.data(), sizes.data(), offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    return all;
  }
#endif
  return mine;
}

void StartClaims() {
  g_claims = 0;
#ifdef TWBMR_MPI
  if (g_count == 1) return;
  if (g_rank == 0) {
    const int zero = 0;
    int old = 0;
    MPI_Fetch_and_op(&zero, &old, MPI_INT, 0, 0, MPI_REPLACE, g_counter_window);
    MPI_Win_flush(0, g_counter_window);
  }
  MPI_Barrier(MPI_COMM_WORLD);  // nobody claims before the counter is 0
#endif
}

int ClaimTasks(int k) {
#ifdef TWBMR_MPI
  if (g_count > 1) {
    int first = 0;
    MPI_Fetch_and_op(&k, &first, MPI_INT, 0, 0, MPI_SUM, g_counter_window);
    MPI_Win_flush(0, g_counter_window);
    return first;
  }
#endif
  const int first = g_claims;
  g_claims += k;
  return first;
}

CollectiveTraffic CollectiveTrafficSoFar() { return g_traffic; }

void CountCollective(double bytes, double seconds) {
  ++g_traffic.batches;
  g_traffic.bytes += bytes;
  g_traffic.seconds += seconds;
}

std::string FormatTraffic(const CollectiveTraffic& t) {
  const double per = t.batches > 0 ? 1.0 / static_cast<double>(t.batches) : 0.0;
  return fmt::format("mpi: {} ranks, {} batches gathered, {:.3g} MB in all ({:.0f} B per batch), {:.2f} s in collectives "
                     "on rank 0 ({:.3g} ms per batch, waiting for the slowest rank included)",
                     g_count, t.batches, t.bytes / 1e6, t.bytes * per, t.seconds, 1e3 * t.seconds * per);
}

bool AgreeStop() {
  bool stop = Interrupted();
#ifdef TWBMR_MPI
  if (g_count > 1) {
    int local = stop ? 1 : 0, any = 0;
    MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    stop = any != 0;
    if (stop && !Interrupted()) RequestStop();
  }
#endif
  return stop;
}

}  // namespace twbmr
