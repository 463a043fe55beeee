// The sumodrive program: `batch`, `bench`, `render-bev`, `train` (and its internal
// `ppo-worker`), `export-policy`, `render-cams`, `collect`, `dataset-info`, `train-perception`,
// `eval-perception`, `export-perception`. Each subcommand's flags and action are in its
// experiments/*_command.cpp (Add...Command). Exit status: 0 ok; 1 a missed `expect:` bound in
// `batch`; 2 bad input (wrong flags, ConfigError, DatasetError: one message naming the file or
// flag and key); 3 a runtime failure (RuntimeFailure or any other exception: a SUMO server that
// died, a failed fork).
#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"
#include "experiments/batch_command.hpp"
#include "experiments/bench_command.hpp"
#include "experiments/collect_command.hpp"
#include "experiments/dataset_info_command.hpp"
#include "experiments/import_osm_command.hpp"
#include "experiments/mpi_world.hpp"
#include "experiments/perception_commands.hpp"
#include "experiments/render_bev_command.hpp"
#include "experiments/render_cams_command.hpp"
#include "experiments/study_command.hpp"
#include "experiments/train_command.hpp"
#include "perception/dataset/dataset_error.hpp"

namespace {

// The footer of the top-level --help.
constexpr const char* kExitStatusHelp =
    "Exit status:\n"
    "  0 ok\n"
    "  1 a missed `expect:` or `expect.episode:` bound (batch, study)\n"
    "  2 bad input (the message names the file or flag and the key)\n"
    "  3 a runtime failure (e.g. a SUMO server that died, a failed fork)\n"
    "  130, 143 stopped by SIGINT, SIGTERM (batch, collect, train, study: what finished is kept)";

// LibTorch allocates and frees tensors of tens of MB per minibatch; glibc's default serves
// those by mmap/munmap, and the page faults cost 10x the compute on this VM (measured:
// 2.4 s vs 0.24 s per 256-sample PPO step). Keep large blocks in the heap instead.
void KeepLargeBlocksInTheHeap() {
  mallopt(M_MMAP_THRESHOLD, 512 << 20);
  mallopt(M_TRIM_THRESHOLD, 1024 << 20);
}

// Training runs LibTorch's OpenMP threads next to env worker processes on few cores: with
// libgomp's default active waiting, a preempted thread makes the other spin (measured 10x
// slower updates on 2 busy cores). libgomp reads OMP_WAIT_POLICY when it loads, so set it
// and restart the program once.
// The same holds for the perception commands on a shared machine (measured: 2 threads 4-6x
// slower than 1 with active waiting while other work ran).
void RestartWithPassiveOpenMpWaits(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if ((cmd == "train" || cmd == "train-perception" || cmd == "eval-perception") && !std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: then go on as we are
  }
}

// Prints the error of a failed command; returns its exit status. In an MPI job the other ranks
// may be waiting for this one in a collective: the whole job ends now with that status.
int ReportError(const std::exception& e, int status) {
  sd::MpiWorld& world = sd::MpiWorld::Get();
  if (world.distributed()) {
    std::fprintf(stderr, "sumodrive: error (rank %d of %d): %s\n", world.rank(), world.size(), e.what());
    world.Abort(status);
  }
  std::fprintf(stderr, "sumodrive: error: %s\n", e.what());
  return status;
}

// Ends MPI (when this run started it: every rank gets here with the same flags); returns `status`.
int Finalized(int status) {
  sd::MpiWorld::Get().Finalize();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  KeepLargeBlocksInTheHeap();
  RestartWithPassiveOpenMpWaits(argc, argv);
  CLI::App app{"sumodrive: sensorimotor RL for urban driving on SUMO"};
  app.require_subcommand(1);
  app.footer(kExitStatusHelp);
  int status = 0;  // set by the subcommand that runs
  sd::AddBatchCommand(app, &status);
  sd::AddBenchCommand(app, &status);
  sd::AddRenderBevCommand(app, &status);
  sd::AddTrainCommand(app, &status);
  sd::AddExportPolicyCommand(app, &status);
  sd::AddPpoWorkerCommand(app, &status);
  sd::AddRenderCamsCommand(app, &status);
  sd::AddCollectCommand(app, &status);
  sd::AddDatasetInfoCommand(app, &status);
  sd::AddTrainPerceptionCommand(app, &status);
  sd::AddEvalPerceptionCommand(app, &status);
  sd::AddExportPerceptionCommand(app, &status);
  sd::AddStudyCommand(app, &status);
  sd::AddImportOsmCommand(app, &status);
  try {
    // MPI only for batch / train / study started by mpirun (experiments/mpi_world.hpp).
    sd::InitMpiWorld(argc > 1 ? argv[1] : "", &argc, &argv);
    app.parse(argc, argv);  // runs the subcommand named
  } catch (const CLI::CallForHelp& e) {
    return Finalized(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return Finalized(app.exit(e));
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return Finalized(2);
  } catch (const sd::ConfigError& e) {
    return ReportError(e, 2);
  } catch (const sd::DatasetError& e) {
    return ReportError(e, 2);
  } catch (const sd::RuntimeFailure& e) {
    return ReportError(e, 3);
  } catch (const std::exception& e) {
    return ReportError(e, 3);
  }
  return Finalized(status);
}
