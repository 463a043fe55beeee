#include "experiments/study_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>

#include "core/config_error.hpp"
#include "experiments/mpi_world.hpp"
#include "experiments/study_runner.hpp"

namespace sd {
namespace {

// `study` is not sharded over MPI ranks yet: N ranks would run every cell N times into one
// folder, so a launch with N > 1 is refused (docs/cluster.md: one study per node with --only).
int RunStudyCommand(const StudyOptions& opt) {
  if (MpiWorld::Get().distributed())
    throw ConfigError(
        "", "mpirun -np",
        "study runs its cells on one machine (--jobs); got " + std::to_string(MpiWorld::Get().size()) + " ranks",
        "start it without mpirun (or -np 1), or split the cells over machines with --only "
        "(docs/cluster.md)");
  return RunStudy(opt);
}

}  // namespace

void AddStudyCommand(CLI::App& app, int* exit_status) {
  auto opt = std::make_shared<StudyOptions>();
  auto* s = app.add_subcommand("study", "run a sweep: every agent x axis point of a study file as a batch cell");
  s->add_option("--config", opt->study_file, "study YAML (see experiments/studies/)")->required();
  s->add_option("--out", opt->out_dir, "study folder (study.json, study.md, cells/<cell>/)")->required();
  s->add_flag("--resume", opt->resume, "skip finished cells of OUT, rerun the others");
  s->add_option("--only", opt->only, "run just this cell (its folder name under OUT/cells/)");
  s->add_option("--jobs", opt->jobs, "cells run at once (default: one per core)");
  s->callback([opt, exit_status] { *exit_status = RunStudyCommand(*opt); });
}

}  // namespace sd
