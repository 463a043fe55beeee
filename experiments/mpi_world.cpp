#include "experiments/mpi_world.hpp"

#include <unistd.h>

#include <cstdlib>
#include <limits>

#include "core/runtime_failure.hpp"

#ifdef SUMODRIVE_HAVE_MPI
// The C API only: mpi.h would otherwise pull in the removed C++ bindings (libmpi_cxx).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace sd {
namespace {

int EnvInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

#ifdef SUMODRIVE_HAVE_MPI
constexpr int kPointToPointTag = 1;  // Send / TryReceive (the collectives have their own)

// MPI counts are int: a message over 2 GiB is refused rather than truncated.
int Count(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw RuntimeFailure("an MPI message of " + std::to_string(n) + " elements is over MPI's int count limit");
  return static_cast<int>(n);
}
// Waits for a nonblocking operation by testing it every millisecond. A blocking MPI call
// busy-waits (Open MPI spins on a core), taking that core from the SUMO and worker processes
// of the ranks still working, which matters wherever ranks share cores; for the exchanges of
// whole episodes and cells (seconds apart) the added latency (<= 1 ms) does not.
void WaitPolitely(MPI_Request* request) {
  for (int done = 0;;) {
    MPI_Test(request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    usleep(1000);
  }
}
#endif

}  // namespace

int LaunchedWorldSize() {
  const int n = EnvInt("OMPI_COMM_WORLD_SIZE", EnvInt("PMI_SIZE", -1));
  if (n > 0) return n;
  return std::getenv("PMIX_RANK") ? 0 : 1;  // 0: launched, size known only after MPI_Init
}

std::vector<std::string> EnvironmentWithoutLauncher() {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string v = *e;
    if (v.rfind("OMPI_", 0) != 0 && v.rfind("PMIX_", 0) != 0 && v.rfind("PMI_", 0) != 0) env.push_back(v);
  }
  return env;
}

MpiWorld& MpiWorld::Get() {
  static MpiWorld world;
  return world;
}

MpiWorld& InitMpiWorld(const std::string& subcommand, int* argc, char*** argv) {
  MpiWorld& w = MpiWorld::Get();
  if (subcommand != "batch" && subcommand != "train" && subcommand != "study") return w;
  if (LaunchedWorldSize() != 1) w.Init(argc, argv);
  return w;
}

#ifdef SUMODRIVE_HAVE_MPI

void MpiWorld::Init(int* argc, char*** argv) {
  if (initialised_) return;
  MPI_Init(argc, argv);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

void MpiWorld::Barrier() {
  if (initialised_) MPI_Barrier(MPI_COMM_WORLD);
}

std::vector<std::string> MpiWorld::AllGather(const std::string& s) {
  if (!distributed()) return {s};
  int len = Count(s.size());
  std::vector<int> lens(size_), offsets(size_);
  MPI_Request req;
  MPI_Iallgather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, MPI_COMM_WORLD, &req);
  WaitPolitely(&req);
  std::size_t total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[r] = Count(total);
    total += lens[r];
  }
  std::string all(total, '\0');
  MPI_Iallgatherv(s.data(), len, MPI_CHAR, all.data(), lens.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD, &req);
  WaitPolitely(&req);
  std::vector<std::string> out;
  for (int r = 0; r < size_; ++r) out.push_back(all.substr(offsets[r], lens[r]));
  return out;
}

std::string MpiWorld::Broadcast(const std::string& s, int from) {
  if (!distributed()) return s;
  unsigned long long len = s.size();
  MPI_Request req;
  MPI_Ibcast(&len, 1, MPI_UNSIGNED_LONG_LONG, from, MPI_COMM_WORLD, &req);
  WaitPolitely(&req);
  std::string out = rank_ == from ? s : std::string(len, '\0');
  MPI_Ibcast(out.data(), Count(len), MPI_CHAR, from, MPI_COMM_WORLD, &req);
  WaitPolitely(&req);
  return out;
}

void MpiWorld::AllReduceSum(std::span<float> v) {
  if (distributed()) MPI_Allreduce(MPI_IN_PLACE, v.data(), Count(v.size()), MPI_FLOAT, MPI_SUM, MPI_COMM_WORLD);
}

void MpiWorld::AllReduceSum(std::span<double> v) {
  if (distributed()) MPI_Allreduce(MPI_IN_PLACE, v.data(), Count(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

void MpiWorld::AllReduceMin(std::span<double> v) {
  if (distributed()) MPI_Allreduce(MPI_IN_PLACE, v.data(), Count(v.size()), MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
}

void MpiWorld::Send(int to, const std::string& s) {
  if (distributed()) MPI_Send(s.data(), Count(s.size()), MPI_CHAR, to, kPointToPointTag, MPI_COMM_WORLD);
}

std::optional<std::pair<int, std::string>> MpiWorld::TryReceive() {
  if (!distributed()) return std::nullopt;
  int ready = 0;
  MPI_Status st;
  MPI_Iprobe(MPI_ANY_SOURCE, kPointToPointTag, MPI_COMM_WORLD, &ready, &st);
  if (!ready) return std::nullopt;
  int len = 0;
  MPI_Get_count(&st, MPI_CHAR, &len);
  std::string s(static_cast<std::size_t>(len), '\0');
  MPI_Recv(s.data(), len, MPI_CHAR, st.MPI_SOURCE, kPointToPointTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return std::make_pair(st.MPI_SOURCE, std::move(s));
}

void MpiWorld::Abort(int status) {
  if (initialised_) MPI_Abort(MPI_COMM_WORLD, status);
}

void MpiWorld::Finalize() {
  if (!initialised_) return;
  MPI_Finalize();
  initialised_ = false;
}

#else  // built without MPI: only the singleton world

void MpiWorld::Init(int*, char***) {
  throw RuntimeFailure("started by mpirun with " + std::to_string(LaunchedWorldSize()) +
                       " ranks, but this sumodrive was built without MPI (install libopenmpi-dev, the "
                       "scripts/bootstrap list, and rebuild), so the ranks would not share the work");
}
void MpiWorld::Barrier() {}
std::vector<std::string> MpiWorld::AllGather(const std::string& s) { return {s}; }
std::string MpiWorld::Broadcast(const std::string& s, int) { return s; }
void MpiWorld::AllReduceSum(std::span<float>) {}
void MpiWorld::AllReduceSum(std::span<double>) {}
void MpiWorld::AllReduceMin(std::span<double>) {}
void MpiWorld::Send(int, const std::string&) {}
std::optional<std::pair<int, std::string>> MpiWorld::TryReceive() { return std::nullopt; }
void MpiWorld::Abort(int) {}
void MpiWorld::Finalize() {}

#endif

}  // namespace sd
