#include "experiments/study_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>

#include "experiments/study_runner.hpp"

namespace sd {

void AddStudyCommand(CLI::App& app, int* exit_status) {
  auto opt = std::make_shared<StudyOptions>();
  auto* s = app.add_subcommand("study", "run a sweep: every agent x axis point of a study file as a batch cell");
  s->add_option("--config", opt->study_file, "study YAML (see experiments/studies/)")->required();
  s->add_option("--out", opt->out_dir, "study folder (study.json, study.md, cells/<cell>/)")->required();
  s->add_flag("--resume", opt->resume, "skip finished cells of OUT, rerun the others");
  s->add_option("--only", opt->only, "run just this cell (its folder name under OUT/cells/)");
  s->add_option("--jobs", opt->jobs, "cells run at once (default: one per core)");
  s->callback([opt, exit_status] { *exit_status = RunStudy(*opt); });
}

}  // namespace sd
