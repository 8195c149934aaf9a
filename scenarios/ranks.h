// The ranks of an MPI job: `mpirun -np N swarm3d batch|tune|reproduce ...` starts N copies of the
// program. Rank 0 runs the command (it owns the terminal and the output folder); the others serve
// it trials (scenarios/trial_farm.h). Built without MPI, or started without an MPI launcher, the
// program is rank 0 of 1 and nothing here talks to anyone.
#pragma once

#include <string>

namespace swarm3d::scenarios {

/// MPI for the life of the process, when an MPI launcher started it (Open MPI's mpirun, or a
/// PMIx/PMI launcher such as SLURM's srun) and the build has MPI; otherwise nothing. Create one
/// in main before any thread starts.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

/// True when this build can take part in an MPI job.
bool MpiBuilt();
/// This process's rank (0 without MPI) and the job's rank count (1 without MPI).
int Rank();
int RankCount();
/// The job's ranks on this machine (the launcher's local size; 1 without MPI).
int LocalRankCount();

/// Messages between ranks, only while RankCount() > 1 and only from the thread that created the
/// MpiSession. Sends never block: the bytes are kept until delivered.
void SendBytes(int to, int tag, std::string bytes);
/// Receives a waiting message from rank `from` (or any rank, −1) with `tag` (or any, −1): false
/// when none is waiting.
bool PollBytes(int from, int tag, std::string& bytes, int& sender, int& received_tag);

}  // namespace swarm3d::scenarios
