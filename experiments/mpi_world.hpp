// MpiWorld: the one place sumodrive talks to MPI (Open MPI). `mpirun -np N sumodrive batch|train|
// study ...` starts N copies of the program, the ranks 0 .. N-1; they deal the work among
// themselves and exchange results through the collectives below. Every collective must be
// called by every rank in the same order.
// AllGather and Broadcast wait without spinning (they test every millisecond: the exchanges of
// episodes and cells are seconds apart, and a spinning rank takes a core from the others' SUMO);
// the AllReduce of gradients, latency bound, waits as Open MPI does (busy).
//
// MPI is initialised only for those three subcommands and only when the program was started
// by an MPI launcher (mpirun / srun set OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK); any other
// run (a plain `sumodrive batch`, the episode and env worker processes a rank starts) never
// touches MPI and is the singleton world: rank 0 of 1, where every collective is a local no-op.
// Built without MPI (SUMODRIVE_HAVE_MPI undefined), a launch with N > 1 is refused
// (RuntimeFailure) instead of running N independent copies into the same folder.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace sd {

class MpiWorld {
 public:
  // The process's world (the singleton world until InitMpiWorld ran).
  static MpiWorld& Get();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }
  bool root() const { return rank_ == 0; }

  void Barrier();
  // `s` of every rank, in rank order, on every rank.
  std::vector<std::string> AllGather(const std::string& s);
  // Rank `from`'s `s` on every rank (the others' argument is ignored).
  std::string Broadcast(const std::string& s, int from = 0);
  // Element-wise sums over the ranks, in place (every rank passes a buffer of the same size).
  void AllReduceSum(std::span<float> values);
  void AllReduceSum(std::span<double> values);
  // Element-wise minima over the ranks, in place.
  void AllReduceMin(std::span<double> values);
  // Point to point (the study's cell reports): `s` to rank `to`; returns once it is sent.
  void Send(int to, const std::string& s);
  // The next message sent to this rank, as (sender, text), or nullopt when none has come yet
  // (never waits). Messages from one sender arrive in the order it sent them.
  std::optional<std::pair<int, std::string>> TryReceive();
  // Ends every rank of the job at once with exit status `status` (for an error on one rank
  // while the others may wait in a collective); returns only in the singleton world.
  void Abort(int status);
  // MPI_Finalize when MPI was initialised (idempotent).
  void Finalize();

  // Initialises MPI (called by InitMpiWorld).
  void Init(int* argc, char*** argv);

 private:
  MpiWorld() = default;
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

// The number of ranks the launcher asked for (1 when not started by an MPI launcher).
int LaunchedWorldSize();
// This process's environment ("NAME=value") without the MPI launcher's variables (OMPI_*,
// PMIX_*, PMI_*): for a child `sumodrive batch|train` of a rank, which must run as a plain
// process rather than join the job as another rank.
std::vector<std::string> EnvironmentWithoutLauncher();
// MpiWorld::Get().Init when `subcommand` is batch, train or study and an MPI launcher started
// us; otherwise nothing. Returns the world.
MpiWorld& InitMpiWorld(const std::string& subcommand, int* argc, char*** argv);

}  // namespace sd
