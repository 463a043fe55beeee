// RunStudy: runs every cell of a study (experiments/study_grid.hpp) as child `batch` processes
// (a training row first runs `train`), N at a time, into OUT/cells/<cell>/ (config.yaml,
// batch/summary.json, batch.log, exit.json), rewriting OUT/study.json and study.md atomically
// after each cell. A cell is finished when its batch exited 0 or 1 and its summary.json holds
// every planned episode; --resume skips finished cells and reruns any other from scratch. A
// folder made from another resolved study (fingerprint) is refused. SIGINT/SIGTERM are
// forwarded to the running cells, which are waited for; the study then exits 130/143.
// Under `mpirun -np N` the cells are dealt to the ranks (experiments/mpi_study.hpp): rank 0
// alone locks OUT and writes study.json; every rank exits with rank 0's status.
#pragma once

#include <string>

namespace sd {

struct StudyOptions {
  std::string study_file;
  std::string out_dir;
  bool resume = false;
  std::string only;  // run just this cell ("" = all)
  int jobs = 0;      // cells at once (0 = std::thread::hardware_concurrency)
};

// The exit status: 0 all cells ran and met their bounds, 1 a cell's batch missed an `expect:`
// bound, 3 a cell failed, 130/143 after SIGINT/SIGTERM. ConfigError on a bad study or folder.
int RunStudy(const StudyOptions& options);

}  // namespace sd
