// StudyRanks: how `mpirun -np N sumodrive study ...` shares a study's cells among the ranks of
// an MPI job (experiments/mpi_world.hpp). Rank 0 alone locks OUT, reads which cells are
// finished and writes study.json / study.md; it deals the cells still to run, the j-th of
// them to rank j mod N, and every rank runs its share with its own --jobs, each cell as child
// processes writing into OUT/cells/<cell>/ as in a one-process study. OUT must therefore be
// one folder every rank sees (a shared file system): Deal checks it and refuses the job
// otherwise. A rank > 0 reports each cell it starts and finishes to rank 0, which records it
// (after each cell, atomically, as for its own cells) and waits until every rank has ended.
// In the singleton world (no mpirun, or -np 1) every call is a no-op and Deal returns the
// queue, so a plain `sumodrive study` behaves as before.
//
// A rank that dies (kill -9, node loss) ends the job: Open MPI sends SIGTERM to the other
// ranks and SIGKILL `odls_base_sigkill_timeout` (1 s) later. Rank 0 then stops its own cells,
// records every running cell (its own and the other ranks') as interrupted at once, waits up to
// 3 s for the reports of the other ranks and ends the job (MPI_Abort with 143 when a rank never
// reported); --resume (with any N) reruns every cell not finished, each once. That record is
// written by a thread the moment the SIGTERM comes (experiments/study_signal_record.hpp), not
// at rank 0's next wait: between two cells rank 0 may be busy writing files for longer than
// the 1 s to the SIGKILL, which left a cell of the dead rank `running` in study.json.
#pragma once

#include <cstddef>
#include <deque>
#include <set>
#include <string>
#include <vector>

namespace sd {

class MpiWorld;

// A report of one rank to rank 0.
struct RankEvent {
  enum class Kind { kStarted, kFinished, kEnded };
  Kind kind = Kind::kEnded;
  int rank = 0;              // the sender
  std::size_t cell = 0;      // kStarted / kFinished: the cell's index in the study
  bool interrupted = false;  // kFinished: the cell was stopped by a signal
  int signal = 0;            // kEnded: the signal that stopped the sender (0 none)
};

class StudyRanks {
 public:
  explicit StudyRanks(MpiWorld& world) : world_(world) {}

  bool root() const;
  bool distributed() const;

  // Collective. Rank 0 passes the cells still to run (the others' `queue` is ignored); returns
  // this rank's share. ConfigError on every rank when a rank does not see rank 0's `out_dir`.
  std::deque<std::size_t> Deal(const std::deque<std::size_t>& queue, const std::string& out_dir);

  // Ranks > 0: tells rank 0 a cell started / finished, and that this rank's cells are all
  // done (`signal`: what stopped them, 0 none). No-ops on rank 0.
  void Started(std::size_t cell);
  void Finished(std::size_t cell, bool interrupted);
  void Ended(int signal);

  // Rank 0: the reports that came since the last call (never waits).
  std::vector<RankEvent> Poll();
  // Rank 0: a rank > 0 has not ended yet.
  bool others_working() const;
  // Rank 0: the cells started on ranks > 0 and not finished.
  const std::set<std::size_t>& running_elsewhere() const { return elsewhere_; }
  // Rank 0: the signal that stopped a rank > 0 (0 none).
  int remote_signal() const { return remote_signal_; }

  // Collective: rank 0's `status` on every rank. On rank 0 while a rank has not ended (it
  // died) it ends the whole job with `status` instead (MPI_Abort) and does not return.
  int Status(int status);

 private:
  void SendToRoot(const std::string& message);

  MpiWorld& world_;
  std::vector<bool> ended_;  // rank 0: per rank, whether it reported kEnded
  std::set<std::size_t> elsewhere_;
  int remote_signal_ = 0;
};

}  // namespace sd
