#include "experiments/study_runner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <thread>

#include "core/config_error.hpp"
#include "experiments/atomic_file.hpp"
#include "experiments/mpi_study.hpp"
#include "experiments/mpi_world.hpp"
#include "experiments/study_fingerprint.hpp"
#include "experiments/study_process.hpp"
#include "experiments/study_report.hpp"

namespace sd {
namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return json();
  return json::parse(in, nullptr, false);  // discarded (is_discarded) when not JSON
}

std::string Now() {
  char b[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

std::string Emit(const YAML::Node& node) {
  YAML::Emitter e;
  e << node;
  return std::string(e.c_str()) + "\n";
}

// Holds an exclusive lock on OUT/study.lock, or ConfigError when another study holds it.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& out) {
    const std::string file = (out / "study.lock").string();
    fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw ConfigError(out.string(), "--out", "cannot create study.lock", "check the folder is writable");
    if (flock(fd_, LOCK_EX | LOCK_NB) != 0)
      throw ConfigError(out.string(), "--out", "another `sumodrive study` is running in this folder",
                        "wait for it, or choose another --out");
  }
  ~FolderLock() { close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// A running cell: which step runs, in which process, since when.
struct Running {
  std::size_t cell;
  int step;  // 0 train (training rows), 1 batch
  Clock::time_point started;
};

class StudyRunner {
 public:
  StudyRunner(StudyConfig study, std::vector<PreparedCell> cells, StudyOptions opt)
      : s_(std::move(study)), cells_(std::move(cells)), opt_(std::move(opt)), states_(cells_.size()) {}
  int Run();

 private:
  fs::path CellDir(std::size_t i) const { return fs::path(opt_.out_dir) / "cells" / cells_[i].cell.name; }
  void CheckOnly() const;
  void OpenFolder();
  std::deque<std::size_t> CellsToRun();
  bool LoadFinished(std::size_t i);
  void StartCell(std::size_t i);
  void Launch(std::size_t i, int step, Clock::time_point started);
  void OnExit(pid_t pid, int code);
  void FinishCell(const Running& r, int code);
  void Forward(int sig);
  void OnRankEvent(const RankEvent& e);
  void RecordLostElsewhere();
  bool WaitingForRanks() const;
  void Report();
  void Progress(std::size_t i);
  int ExitStatus() const;

  StudyConfig s_;
  std::vector<PreparedCell> cells_;
  StudyOptions opt_;
  StudyRanks ranks_{MpiWorld::Get()};  // the cells shared over MPI ranks (experiments/mpi_study.hpp)
  std::vector<CellState> states_;
  std::string fingerprint_;
  json run_;
  std::unique_ptr<StudySignals> signals_;
  std::map<pid_t, Running> running_;
  int signal_ = 0;
  bool launch_ = true;  // false once a signal came
  std::size_t to_run_ = 0, finished_now_ = 0;
  Clock::time_point t0_ = Clock::now();
  Clock::time_point stopped_at_;  // when the signal came
  double wall_before_ = 0;        // s, of earlier invocations
};

void StudyRunner::CheckOnly() const {
  if (opt_.only.empty()) return;
  for (const PreparedCell& c : cells_)
    if (c.cell.name == opt_.only) return;
  throw ConfigError("", "--only", "the study has no cell named '" + opt_.only + "'",
                    "cell names are the folders of OUT/cells/, e.g. " + cells_.front().cell.name);
}

void StudyRunner::OpenFolder() {
  const fs::path out(opt_.out_dir);
  const fs::path file = out / "study.json";
  run_ = {{"started", Now()}, {"wall_seconds", 0.0}};
  if (fs::exists(file)) {
    if (!opt_.resume && opt_.only.empty())
      throw ConfigError(out.string(), "--out", "already holds a study (study.json)",
                        "pass --resume to finish it, or choose another --out");
    const json old = ReadJson(file);
    if (old.is_discarded() || !old.is_object())
      throw ConfigError(file.string(), "", "cannot be read back", "remove the folder or choose another --out");
    if (old.value("fingerprint", "") != fingerprint_)
      throw ConfigError(file.string(), "fingerprint",
                        "the folder was made from another study (hash " + old.value("fingerprint", "") +
                            " in the folder, " + fingerprint_ +
                            " now: axes, agents, seeds, configs or checkpoints differ)",
                        "resume with the study file it was made from, or choose another --out");
    if (old.contains("run") && old["run"].is_object()) {
      run_["started"] = old["run"].value("started", Now());
      wall_before_ = old["run"].value("wall_seconds", 0.0);
    }
  }
  fs::create_directories(out / "cells");
}

bool StudyRunner::LoadFinished(std::size_t i) {
  const json exit = ReadJson(CellDir(i) / "exit.json");
  if (!exit.is_object()) return false;
  const int code = exit.value("exit", -1);
  const json summary = ReadJson(CellDir(i) / "batch" / "summary.json");
  CellState& st = states_[i];
  st.exit = code;
  st.wall_seconds = exit.value("wall_seconds", 0.0);
  if ((code == 0 || code == 1) && SummaryComplete(summary)) {
    st.status = CellStatus::kDone;
    ReadCellMetrics(summary, st);
    return true;
  }
  st.status = CellStatus::kFailed;
  return false;
}

std::deque<std::size_t> StudyRunner::CellsToRun() {
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const bool finished = LoadFinished(i);
    if (opt_.only.empty() ? !finished : cells_[i].cell.name == opt_.only) queue.push_back(i);
  }
  return queue;
}

void StudyRunner::StartCell(std::size_t i) {
  const fs::path dir = CellDir(i);
  fs::remove_all(dir);  // an unfinished cell reruns from scratch
  fs::create_directories(dir);
  WriteFileAtomic((dir / "config.yaml").string(), Emit(cells_[i].config));
  if (cells_[i].trains()) WriteFileAtomic((dir / "train_config.yaml").string(), Emit(cells_[i].train_config));
  states_[i] = CellState{};
  states_[i].status = CellStatus::kRunning;
  Launch(i, cells_[i].trains() ? 0 : 1, Clock::now());
  ranks_.Started(i);
}

void StudyRunner::Launch(std::size_t i, int step, Clock::time_point started) {
  const fs::path dir = CellDir(i);
  std::vector<std::string> argv = {"/proc/self/exe"};
  if (step == 0) {
    argv.insert(argv.end(), {"train", "--config", (dir / "train_config.yaml").string(), "--out",
                             (dir / "train").string(), "--quiet"});
  } else {
    std::string agent = s_.agents[cells_[i].cell.agent].spec;
    if (cells_[i].trains()) {
      const fs::path best = dir / "train" / "best.pt";
      agent = "ppo:" + (fs::exists(best) ? best : dir / "train" / "last.pt").string();
    }
    argv.insert(argv.end(), {"batch", "--config", (dir / "config.yaml").string(), "--out", (dir / "batch").string(),
                             "--agent", agent, "--quiet"});
  }
  const std::string log = (dir / (step == 0 ? "train.log" : "batch.log")).string();
  const pid_t pid = SpawnLogged(argv, log, signals_->old_mask());
  running_[pid] = {i, step, started};
}

void StudyRunner::FinishCell(const Running& r, int code) {
  CellState& st = states_[r.cell];
  st.wall_seconds = std::chrono::duration<double>(Clock::now() - r.started).count();
  WriteFileAtomic(
      (CellDir(r.cell) / "exit.json").string(),
      json{{"exit", code}, {"step", r.step == 0 ? "train" : "batch"}, {"wall_seconds", st.wall_seconds}}.dump() + "\n");
  if (!LoadFinished(r.cell) && signal_) st.status = CellStatus::kInterrupted;
  ranks_.Finished(r.cell, st.status == CellStatus::kInterrupted);
  ++finished_now_;
  Progress(r.cell);
  Report();
}

void StudyRunner::OnExit(pid_t pid, int code) {
  const auto it = running_.find(pid);
  if (it == running_.end()) return;
  const Running r = it->second;
  running_.erase(it);
  if (r.step == 0 && code == 0 && launch_) {
    Launch(r.cell, 1, r.started);  // trained: now score it
    return;
  }
  FinishCell(r, code);
}

void StudyRunner::Forward(int sig) {
  std::fprintf(stderr, "study: %s: stopping the %zu running cell(s)\n", sig == SIGINT ? "SIGINT" : "SIGTERM",
               running_.size());
  for (const auto& [pid, r] : running_) kill(-pid, sig);
}

// Rank 0: what a rank > 0 reported about its cells (their files are in the shared OUT).
void StudyRunner::OnRankEvent(const RankEvent& e) {
  if (e.kind == RankEvent::Kind::kEnded) return;
  CellState& st = states_[e.cell];
  if (e.kind == RankEvent::Kind::kStarted) {
    st = CellState{};
    st.status = CellStatus::kRunning;
  } else {
    if (!LoadFinished(e.cell) && e.interrupted) st.status = CellStatus::kInterrupted;
    ++finished_now_;
    Progress(e.cell);
  }
  Report();
}

// Rank 0 of an MPI job on a signal (as when a rank died): every running cell, its own (being
// stopped) and the other ranks', is recorded interrupted at once, before Open MPI's SIGKILL
// may end this rank; the reports that still come update them.
void StudyRunner::RecordLostElsewhere() {
  if (!ranks_.distributed() || !ranks_.root()) return;
  for (const auto& [pid, r] : running_) states_[r.cell].status = CellStatus::kInterrupted;
  std::string names;
  for (std::size_t i : ranks_.running_elsewhere()) {
    states_[i].status = CellStatus::kInterrupted;
    names += " " + cells_[i].cell.name;
  }
  std::fprintf(stderr, "study: recorded interrupted, running on other ranks:%s (--resume reruns them)\n",
               names.empty() ? " none" : names.c_str());
  Report();
}

// Rank 0: whether to keep waiting for the reports of ranks > 0; after a signal at most
// kRankGrace (a rank that died never reports; Open MPI is ending the job anyway).
bool StudyRunner::WaitingForRanks() const {
  constexpr std::chrono::seconds kRankGrace{3};
  return ranks_.others_working() && (!signal_ || Clock::now() - stopped_at_ < kRankGrace);
}

void StudyRunner::Report() {
  if (!ranks_.root()) return;  // rank 0 alone writes study.json / study.md
  run_["wall_seconds"] = wall_before_ + std::chrono::duration<double>(Clock::now() - t0_).count();
  WriteStudyReport(opt_.out_dir, StudyJson(s_, cells_, states_, fingerprint_, run_));
}

void StudyRunner::Progress(std::size_t i) {
  if (!ranks_.root()) return;
  const CellState& st = states_[i];
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0_).count();
  const double eta = elapsed / static_cast<double>(finished_now_) * static_cast<double>(to_run_ - finished_now_);
  std::string ds = st.metrics.is_object() && st.metrics.contains("driving_score")
                       ? ", DS " + std::to_string(st.metrics["driving_score"].get<double>()).substr(0, 5)
                       : "";
  std::fprintf(stderr, "study: [%zu/%zu] %s %s (exit %d%s, %.1f s); elapsed %.0f s, ETA %.0f s\n", finished_now_,
               to_run_, CellStatusName(st.status), cells_[i].cell.name.c_str(), st.exit, ds.c_str(), st.wall_seconds,
               elapsed, eta);
}

int StudyRunner::ExitStatus() const {
  if (signal_) return 128 + signal_;
  if (ranks_.remote_signal()) return 128 + ranks_.remote_signal();
  int status = 0;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (!opt_.only.empty() && cells_[i].cell.name != opt_.only) continue;
    if (states_[i].status != CellStatus::kDone) return 3;
    if (states_[i].exit == 1) status = 1;
  }
  return status;
}

int StudyRunner::Run() {
  fingerprint_ = StudyFingerprint(s_, cells_);
  CheckOnly();
  std::optional<FolderLock> lock;  // in an MPI job rank 0 alone owns the folder
  std::deque<std::size_t> queue;
  if (ranks_.root()) {
    OpenFolder();
    lock.emplace(opt_.out_dir);
    queue = CellsToRun();
  }
  to_run_ = queue.size();
  queue = ranks_.Deal(queue, opt_.out_dir);  // this rank's share of them
  const std::size_t jobs = opt_.jobs > 0 ? static_cast<std::size_t>(opt_.jobs)
                                         : std::max<std::size_t>(1, std::thread::hardware_concurrency());
  if (ranks_.root())
    std::fprintf(stderr, "study %s: %zu cells, %zu to run, %zu at a time -> %s\n", s_.name.c_str(), cells_.size(),
                 to_run_, jobs, opt_.out_dir.c_str());
  signals_ = std::make_unique<StudySignals>();
  Report();
  while (!queue.empty() || !running_.empty() || WaitingForRanks()) {
    bool started = false;
    for (; launch_ && running_.size() < jobs && !queue.empty(); started = true) {
      StartCell(queue.front());
      queue.pop_front();
    }
    if (started) Report();  // study.json names the running cells
    if (const int sig = signals_->Wait(ranks_.distributed() ? 0.2 : 1.0); sig && !signal_) {
      signal_ = sig;
      stopped_at_ = Clock::now();
      launch_ = false;
      queue.clear();
      Forward(sig);
      RecordLostElsewhere();
    }
    int status = 0;
    for (pid_t pid; (pid = waitpid(-1, &status, WNOHANG)) > 0;) OnExit(pid, ExitCode(status));
    for (const RankEvent& e : ranks_.Poll()) OnRankEvent(e);
  }
  ranks_.Ended(signal_);
  Report();
  signals_.reset();
  return ranks_.Status(ExitStatus());
}

}  // namespace

int RunStudy(const StudyOptions& options) {
  if (options.jobs < 0) throw ConfigError("", "--jobs", "expected a number of processes >= 1 (0 = one per core)");
  StudyConfig study = LoadStudyConfig(options.study_file);
  std::vector<PreparedCell> cells = PrepareStudyCells(study);
  StudyRunner runner(std::move(study), std::move(cells), options);
  return runner.Run();
}

}  // namespace sd
