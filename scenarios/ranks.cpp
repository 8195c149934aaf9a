#include "scenarios/ranks.h"

#include <cstdlib>
#include <list>
#include <stdexcept>

#ifdef SWARM3D_HAVE_MPI
#include <mpi.h>
#endif

namespace swarm3d::scenarios {
namespace {

int g_rank = 0;
int g_size = 1;
int g_local_size = 1;
bool g_active = false;

// set by every MPI launcher we know: Open MPI, PMIx (Open MPI 4+, SLURM's srun --mpi=pmix), PMI
bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

#ifdef SWARM3D_HAVE_MPI
// sends still on their way, with the bytes they read
struct PendingSend {
  std::string bytes;
  MPI_Request request = MPI_REQUEST_NULL;
};
std::list<PendingSend> g_pending;

void ReapSends() {
  for (auto it = g_pending.begin(); it != g_pending.end();) {
    int done = 0;
    MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
    it = done ? g_pending.erase(it) : std::next(it);
  }
}
#endif

void RequireActive() {
  if (!g_active) throw std::logic_error("ranks: no MPI job to send to");
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
#ifdef SWARM3D_HAVE_MPI
  if (!LaunchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  MPI_Comm local;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &local);
  MPI_Comm_size(local, &g_local_size);
  MPI_Comm_free(&local);
  g_active = true;
#else
  (void)argc;
  (void)argv;
  (void)LaunchedByMpi;
#endif
}

MpiSession::~MpiSession() {
#ifdef SWARM3D_HAVE_MPI
  if (!g_active) return;
  for (PendingSend& p : g_pending) MPI_Wait(&p.request, MPI_STATUS_IGNORE);
  g_pending.clear();
  g_active = false;
  MPI_Finalize();
#endif
}

bool MpiBuilt() {
#ifdef SWARM3D_HAVE_MPI
  return true;
#else
  return false;
#endif
}

int Rank() { return g_rank; }
int RankCount() { return g_size; }
int LocalRankCount() { return g_local_size; }

void SendBytes(int to, int tag, std::string bytes) {
  RequireActive();
#ifdef SWARM3D_HAVE_MPI
  ReapSends();
  g_pending.push_back({std::move(bytes), MPI_REQUEST_NULL});
  PendingSend& p = g_pending.back();
  MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD,
            &p.request);
#else
  (void)to;
  (void)tag;
  (void)bytes;
#endif
}

bool PollBytes(int from, int tag, std::string& bytes, int& sender, int& received_tag) {
  RequireActive();
#ifdef SWARM3D_HAVE_MPI
  ReapSends();
  int waiting = 0;
  MPI_Status status;
  MPI_Iprobe(from < 0 ? MPI_ANY_SOURCE : from, tag < 0 ? MPI_ANY_TAG : tag, MPI_COMM_WORLD,
             &waiting, &status);
  if (!waiting) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  bytes.resize(static_cast<size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  sender = status.MPI_SOURCE;
  received_tag = status.MPI_TAG;
  return true;
#else
  (void)from;
  (void)tag;
  (void)bytes;
  (void)sender;
  (void)received_tag;
  return false;
#endif
}

}  // namespace swarm3d::scenarios
